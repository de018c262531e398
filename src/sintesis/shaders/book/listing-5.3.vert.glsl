// Listing 5.3: Phong shading — the vertex stage. It only computes the three
// vectors of the lighting model, in eye coordinates; the rasteriser
// interpolates them and the fragment stage evaluates Listing 5.1 per fragment.
// Written for a point light: Lp is a position (w = 1).

// Vertex shader ------------------------------------------------
uniform mat4 projection, camera, transf;
uniform mat3 normal;
uniform vec4 Lp; // fuente de luz

in vec3 posicion, vNormal; // recibe vértice y normal
out vec3 N, L, V; // los vectores

void main()
{
    vec4 ecPosition = camera * transf * vec4(posicion, 1.0);

    N = normalize(normal * vNormal);
    // Erratum: Lp must be in eye coordinates too, as ecPosition is (the book does not say); sintesis passes it so.
    L = vec3(normalize(Lp - ecPosition));
    V = normalize(vec3(-ecPosition));

    gl_Position = projection * ecPosition;
}
