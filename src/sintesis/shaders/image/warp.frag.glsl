// The warped mesh samples the image with the texture coordinates it carries.

#include "common.glsl"

void main()
{
    frag_color = texture(image, v_texcoord);
}
