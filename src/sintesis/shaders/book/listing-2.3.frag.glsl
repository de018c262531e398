// Listing 2.3: shader and the indices of the vertex attributes — the fragment stage.
// The fragment's colour is the interpolated vertex colour.
// sintesis replaces the #version line below by "#version 330 core".
#version 140

in vec4 nuevoColor;
out vec4 colorFragmento;

void main(void)
{
    colorFragmento = nuevoColor;
}
