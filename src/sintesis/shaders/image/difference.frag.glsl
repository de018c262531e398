// Difference of two images (Exercise 9.1): |a - b| per colour channel.
// The result is as opaque as the more opaque of the two.

in vec2 v_texcoord;
out vec4 frag_color;

uniform sampler2D image_a;
uniform sampler2D image_b;

void main()
{
    vec4 color_a = texture(image_a, v_texcoord);
    vec4 color_b = texture(image_b, v_texcoord);
    frag_color = vec4(abs(color_a.rgb - color_b.rgb), max(color_a.a, color_b.a));
}
