// Listing 2.3: shader and the indices of the vertex attributes — the vertex stage.
// Two attributes per vertex, its position and its colour; the colour leaves as
// nuevoColor and the rasteriser interpolates it across the primitive. The
// position is used as given (clip coordinates), as in Listing 1.2.
// sintesis replaces the #version line below by "#version 330 core".
#version 140

in vec3 posicion;
in vec3 color;
out vec4 nuevoColor;

void main()
{
    nuevoColor = vec4(color, 1.0);
    gl_Position = vec4(posicion, 1.0);
}
