// Brightness (Listing 9.1): multiply the colour by alpha.
// alpha = 1 leaves the image as it is, > 1 brightens it, < 1 darkens it.

#include "common.glsl"

uniform float alpha;

void main()
{
    vec4 color = texture(image, v_texcoord);
    frag_color = vec4(color.rgb * alpha, color.a);
}
