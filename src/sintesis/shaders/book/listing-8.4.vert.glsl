// Listing 8.4 (section 8.3) — the vertex stage, not printed in the book. The
// 3D texture is read with the vertex's own coordinates (object space), so the
// same point of the object always gets the same texel however it moves. The
// vertex is lit as in Listing 5.2 (Listing 5.1's phong, a point light) and the
// fragment stage multiplies the light by the texture.

uniform mat4 projection, camera, transf; // matrices
uniform mat3 normal;
uniform vec4 Ka, Kd, Ks; // material
uniform float alfa;
uniform vec4 Lp, La, Ld, Ls; // fuente de luz

in vec3 posicion, vNormal;
out vec3 coordVertice;
out vec4 nuevoColor;

#include "listing-5.1.glsl"

void main()
{
    vec4 ecPosition = camera * transf * vec4(posicion, 1.0);
    vec3 N = normalize(normal * vNormal);
    vec3 L = normalize(vec3(Lp - ecPosition));
    vec3 V = normalize(vec3(-ecPosition));

    nuevoColor = phong(N, L, V);
    coordVertice = posicion;
    gl_Position = projection * ecPosition;
}
