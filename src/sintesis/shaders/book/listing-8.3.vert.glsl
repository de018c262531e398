// Listing 8.3 — the vertex stage, not printed in the book. It lights the
// vertex as Listing 5.2 does (Listing 5.1's phong, a point light) and hands
// the colour and the texture coordinates on to the fragment stage. The
// attribute cannot share the name coordTextura with the output the fragment
// stage reads, so it is read under sintesis's name, in_texcoord.

uniform mat4 projection, camera, transf; // matrices
uniform mat3 normal;
uniform vec4 Ka, Kd, Ks; // material
uniform float alfa;
uniform vec4 Lp, La, Ld, Ls; // fuente de luz

in vec3 posicion, vNormal;
in vec2 in_texcoord;
out vec3 color;
out vec2 coordTextura;

#include "listing-5.1.glsl"

void main()
{
    vec4 ecPosition = camera * transf * vec4(posicion, 1.0);
    vec3 N = normalize(normal * vNormal);
    vec3 L = normalize(vec3(Lp - ecPosition));
    vec3 V = normalize(vec3(-ecPosition));

    color = vec3(phong(N, L, V));
    coordTextura = in_texcoord;
    gl_Position = projection * ecPosition;
}
