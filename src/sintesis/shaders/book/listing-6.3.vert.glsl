// Listing 6.3 — the vertex stage, not printed in the book. It transforms the
// vertex as Listing 5.2 does and hands the texture coordinates on, so the
// rasteriser interpolates them for the fragment stage. The attribute cannot
// share the name coordTextura with the output the fragment stage reads, so it
// is read under sintesis's name for the texture coordinates, in_texcoord.

uniform mat4 projection, camera, transf; // matrices

in vec3 posicion;
in vec2 in_texcoord;
out vec2 coordTextura;

void main()
{
    coordTextura = in_texcoord;
    gl_Position = projection * camera * transf * vec4(posicion, 1.0);
}
