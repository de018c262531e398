// Greyscale (section 9.1.3, Figure 9.2(d)): a weighted mean of the three
// channels. The book's weights are (1/3, 1/3, 1/3); Rec. 709 luma uses
// (0.2126, 0.7152, 0.0722), applied to the stored values as the book does.

#include "common.glsl"

uniform vec3 weights;

void main()
{
    vec4 color = texture(image, v_texcoord);
    float grey = luminance(color.rgb, weights);
    frag_color = vec4(vec3(grey), color.a);
}
