// Listing 5.2: Gouraud shading — the vertex stage. The lighting model
// (Listing 5.1) is evaluated once per vertex, in eye coordinates, and the
// colour is interpolated across each triangle by the rasteriser.
// Written for a point light: Lp is a position (w = 1).

// Vertex shader ------------------------------------------------
uniform mat4 projection, camera, transf; // matrices
uniform mat3 normal;
uniform vec4 Ka, Kd, Ks; // material
uniform float alfa;
uniform vec4 Lp, La, Ld, Ls; // fuente de luz

in vec3 posicion, vNormal; // recibe vértice y normal
out vec4 nuevoColor; // color del vértice

// phong(N, L, V) reads the uniforms above, so it comes after them.
#include "listing-5.1.glsl"

void main()
{
    vec4 ecPosition = camera * transf * vec4(posicion, 1.0);
    vec3 N = normalize(normal * vNormal);
    // Erratum: Lp must be in eye coordinates too, as ecPosition is (the book does not say); sintesis passes it so.
    vec3 L = normalize(vec3(Lp - ecPosition));
    vec3 V = normalize(vec3(-ecPosition));

    nuevoColor = phong(N, L, V);
    gl_Position = projection * ecPosition;
}
