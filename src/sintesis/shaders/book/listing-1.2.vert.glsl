// Listing 1.2: a very basic shader — the vertex stage (vertexShaderSource).
// The position goes straight to gl_Position: nothing transforms it, so the
// vertices must already be in clip coordinates, between -1 and 1.
// sintesis replaces the #version line below by "#version 330 core".
#version 140

in vec4 posicion;

void main()
{
    gl_Position = posicion;
}
