// Shared by the fragment shaders of chapter 9: the source image, the texture
// coordinate of this fragment and the output colour.
//
// Effects change the colour (rgb) and keep the source's opacity (a), so an
// opaque image stays opaque whatever the effect does to its colour.

uniform sampler2D image;

in vec2 v_texcoord;
out vec4 frag_color;

// Weighted sum of the colour channels (greyscale, luma).
float luminance(vec3 color, vec3 weights)
{
    return dot(color, weights);
}
