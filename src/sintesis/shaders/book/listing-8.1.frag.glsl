// Listing 8.1: environment cube mapping — the fragment stage. texture() on a
// samplerCube picks the face by the largest component of the vector and the
// coordinates in it by the OpenGL rule (see the Errata about eq 8.1); the
// vector need not be of unit length.

// Fragment shader ----------------------------------------------
uniform samplerCube mapa;

in vec3 reflexion;
out vec4 colorFragmento;

void main()
{
    vec3 color = vec3(texture(mapa, reflexion));
    colorFragmento = vec4(color, 1.0);
}
