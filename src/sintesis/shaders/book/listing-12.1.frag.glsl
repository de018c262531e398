// Listing 12.1 — the fragment stage, not printed in the book: the colour lit
// per vertex, interpolated (as in Listing 5.2).

in vec4 nuevoColor;
out vec4 colorFragmento;

void main()
{
    colorFragmento = nuevoColor;
}
