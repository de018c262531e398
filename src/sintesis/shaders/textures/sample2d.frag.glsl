// Listing 6.3: the texel for the interpolated texture coordinates, after the texture's
// wrap (repeat / clamp / mirror) and filter (nearest / linear / mipmaps).
uniform sampler2D image;

in vec2 v_texcoord;
out vec4 frag_color;

void main()
{
    frag_color = texture(image, v_texcoord);
}
