// The textured full-screen shape of section 9.4: the colour is the texture's.

#include "common.glsl"

void main()
{
    frag_color = texture(image, v_texcoord);
}
