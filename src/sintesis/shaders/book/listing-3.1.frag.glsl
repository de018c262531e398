// Listing 3.1 — the fragment stage, not printed in the book.
// It shows the transformed normal as a colour (each component from [-1, 1]
// to [0, 1]), so the effect of N can be seen: faces that turn with M change colour.

in vec3 normal;
out vec4 colorFragmento;

void main()
{
    colorFragmento = vec4(0.5 * normalize(normal) + 0.5, 1.0);
}
