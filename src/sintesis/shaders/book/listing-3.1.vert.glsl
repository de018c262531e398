// Listing 3.1: shader to transform the position and the normal of each vertex.
// M and N are built by the application (N = transpose(inverse(M)) of its upper
// 3×3) so the shader only multiplies; the normal must be renormalised after it.
// As in chapter 3 there is no camera yet: M alone takes the vertex to clip
// coordinates, so the model must fit in the cube from -1 to 1.

uniform mat4 M; // matriz de transformación del modelo
uniform mat3 N; // matriz de transformación de la normal

in vec3 posicion, vNormal;
out vec3 normal;

void main()
{
    normal = normalize(N * vNormal);
    gl_Position = M * vec4(posicion, 1.0);
}
