// Geometric transforms on a textured rectangle (section 9.4): the vertex
// shader moves the rectangle's corners, the texture goes with them.
// Flips are a scale by -1 about the centre (Exercise 9.4); scaling draws the
// rectangle into a framebuffer of the scaled size.

in vec2 in_position;
out vec2 v_texcoord;

uniform mat3 transform;

void main()
{
    v_texcoord = in_position * 0.5 + 0.5;
    vec3 p = transform * vec3(in_position, 1.0);
    gl_Position = vec4(p.xy, 0.0, 1.0);
}
