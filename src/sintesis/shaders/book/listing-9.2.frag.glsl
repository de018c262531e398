// Listing 9.2: fragment shader that blends two images (section 9.1.4, Figure 9.3).
// mix(x, y, alfa) = x (1 - alfa) + y alfa, on all four channels.
//
// As printed. Both images are textures; sintesis binds the first input to imagenA and the
// second to imagenB, and gives coordenadaTextura, the centre of this pixel in [0, 1]^2.
//
//     sintesis image shader book:listing-9.2 a.png b.png -o out.png --set alfa=0.33

uniform float alfa;
uniform sampler2D imagenA, imagenB;

in vec2 coordenadaTextura;
out vec4 colorFragmento;

void main()
{
    vec4 colorA = texture(imagenA, coordenadaTextura.st);
    vec4 colorB = texture(imagenB, coordenadaTextura.st);

    colorFragmento = mix(colorA, colorB, alfa);
}
