// Listing 6.3: access to the texture from the fragment shader. texture()
// returns the texel at the interpolated coordinates, already wrapped and
// filtered as the application set up the texture object (Listing 6.2). Which
// texture unit Img reads is chosen by the application (glUniform1i).

uniform sampler2D Img;

in vec2 coordTextura;
out vec4 colorFragmento;

void main()
{
    colorFragmento = texture(Img, coordTextura);
}
