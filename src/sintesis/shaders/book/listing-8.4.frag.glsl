// Listing 8.4 creates a 3D texture (glTexImage3D); section 8.3 reads it in the
// fragment shader with one line, printed here as in the book:
//     vec4 valor = texture(madera, coordVertice * S1) * S2;
// S1 scales the coordinates (how often the pattern repeats over the object)
// and S2 the value read. The rest of this stage is not printed in the book:
// the value modulates the colour lit per vertex.

uniform sampler3D madera;
uniform float S1, S2;

in vec3 coordVertice;
in vec4 nuevoColor;
out vec4 colorFragmento;

void main()
{
    vec4 valor = texture(madera, coordVertice * S1) * S2;
    colorFragmento = vec4(vec3(nuevoColor) * vec3(valor), 1.0);
}
