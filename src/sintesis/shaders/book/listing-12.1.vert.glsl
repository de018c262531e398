// Listing 12.1: a vertex displaced by a noise function and a time value. The
// application updates tiempo every frame; adding it to the coordinates that
// read the noise texture slides the noise over the surface, so the whole
// surface ripples. S1 scales the coordinates, S2 the displacement.
// The lines the book elides ("...") are written in the style of Listing 5.2:
// the displaced vertex is transformed and lit there (with Listing 5.1's phong
// and the undisplaced normal), and its colour goes to the fragment stage.

uniform sampler2D ruido;
uniform float tiempo, S1, S2;

// Not printed in the book (the first "..."): the matrices, material and light of Listing 5.2.
uniform mat4 projection, camera, transf; // matrices
uniform mat3 normal;
uniform vec4 Ka, Kd, Ks; // material
uniform float alfa;
uniform vec4 Lp, La, Ld, Ls; // fuente de luz

in vec4 posicion;
in vec2 coordTextura;
in vec3 vNormal;                 // not printed in the book
out vec4 nuevoColor;             // not printed in the book

#include "listing-5.1.glsl"

void main()
{
    vec3 valor = vec3(texture(ruido, (coordTextura * S1) + tiempo)) * S2;
    vec3 nuevaPosicion = posicion.xyz + valor;

    // Not printed in the book (the second "..."): transform and light the displaced vertex.
    vec4 ecPosition = camera * transf * vec4(nuevaPosicion, 1.0);
    vec3 N = normalize(normal * vNormal);
    vec3 L = normalize(vec3(Lp - ecPosition));
    vec3 V = normalize(vec3(-ecPosition));
    nuevoColor = phong(N, L, V);
    gl_Position = projection * ecPosition;
}
