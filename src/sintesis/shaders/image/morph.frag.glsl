// Morph colour: the two warped images cross-fade with the same t that moves
// the vertices.

in vec2 v_texcoord_a;
in vec2 v_texcoord_b;
out vec4 frag_color;

uniform sampler2D image_a;
uniform sampler2D image_b;
uniform float t;

void main()
{
    vec4 color_a = texture(image_a, v_texcoord_a);
    vec4 color_b = texture(image_b, v_texcoord_b);
    frag_color = mix(color_a, color_b, t);
}
