// Blend of two images (Listing 9.2, Figure 9.3): mix(a, b, alpha) = a (1 - alpha) + b alpha.

in vec2 v_texcoord;
out vec4 frag_color;

uniform float alpha;
uniform sampler2D image_a;
uniform sampler2D image_b;

void main()
{
    vec4 color_a = texture(image_a, v_texcoord);
    vec4 color_b = texture(image_b, v_texcoord);
    frag_color = mix(color_a, color_b, alpha);
}
