// A rectangle covering the whole framebuffer (section 9.1): every effect of
// chapter 9 is a fragment shader run once per output pixel over it.
//
// in_position is in [-1, 1]^2 (normalised device coordinates); the texture
// coordinate of a fragment is its centre in [0, 1]^2, (x + 0.5) / width.

in vec2 in_position;
out vec2 v_texcoord;

void main()
{
    v_texcoord = in_position * 0.5 + 0.5;
    gl_Position = vec4(in_position, 0.0, 1.0);
}
