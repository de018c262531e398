// Listing 8.1: environment cube mapping — the vertex stage. The vector from
// the eye to the vertex is reflected about the normal (reflect(I, N) =
// I − 2(N·I)N); the rasteriser interpolates it for each fragment.

// Vertex shader ------------------------------------------------
uniform mat4 projection, camera, transf; // matrices
uniform mat3 normal;

in vec3 posicion, vNormal; // recibe vértice y normal
out vec3 reflexion; // vector de reflexión

void main()
{
    vec4 ecPosition = camera * transf * vec4(posicion, 1.0);
    vec3 N = normalize(normal * vNormal);
    // Erratum: reflect() gives the vector in eye coordinates but the cube map is fixed to the world;
    // the inverse of the camera's rotation turns it back, or the reflection would turn with the camera.
    reflexion = inverse(mat3(camera)) * reflect(ecPosition.xyz, N);
    gl_Position = projection * ecPosition;
}
