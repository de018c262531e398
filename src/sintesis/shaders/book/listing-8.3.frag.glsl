// Listing 8.3: a lattice texture. A procedural texture: no image is read; the
// fractional part of the texture coordinates, repeated nVeces times, decides
// whether the fragment is kept. Where it is past talla in both s and t the
// fragment is discarded, which leaves a hole in the surface.

in vec3 color;
in vec2 coordTextura;
out vec4 colorFragmento;

uniform vec2 nVeces;
uniform vec2 talla;

void main()
{
    float s = fract(coordTextura.s * nVeces.s);
    float t = fract(coordTextura.t * nVeces.t);

    if ((s > talla.s) && (t > talla.t)) discard;

    colorFragmento = vec4(color, 1.0);
}
