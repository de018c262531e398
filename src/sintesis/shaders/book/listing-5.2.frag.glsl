// Listing 5.2: Gouraud shading — the fragment stage: the interpolated vertex colour.

// Fragment shader ----------------------------------------------
in vec4 nuevoColor;
out vec4 colorFragmento;

void main()
{
    colorFragmento = nuevoColor;
}
