// Listing 1.2: a very basic shader — the fragment stage (fragmentShaderSource).
// Every fragment is painted red (RGBA).
// sintesis replaces the #version line below by "#version 330 core".
#version 140

out vec4 color;

void main(void)
{
    color = vec4(1.0, 0.0, 0.0, 1.0);
}
