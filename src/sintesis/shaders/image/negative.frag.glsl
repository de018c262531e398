// Negative (section 9.1.2): one minus the colour.

#include "common.glsl"

void main()
{
    vec4 color = texture(image, v_texcoord);
    frag_color = vec4(1.0 - color.rgb, color.a);
}
