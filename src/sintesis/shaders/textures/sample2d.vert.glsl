// A textured rectangle: positions in clip space, texture coordinates per vertex (section 6.4).
in vec2 in_position;
in vec2 in_texcoord;
out vec2 v_texcoord;

void main()
{
    v_texcoord = in_texcoord;
    gl_Position = vec4(in_position, 0.0, 1.0);
}
