// Geometric transforms on a textured full-screen shape (section 9.4): the vertex
// shader moves its corners, the texture goes with them.
// Flips are a scale by -1 about the centre (Exercise 9.4); scaling draws the
// shape into a framebuffer of the scaled size.
#include "common/fullscreen.glsl"

out vec2 v_texcoord;

uniform mat3 transform;

void main()
{
    vec2 p = fullscreen_position();
    v_texcoord = fullscreen_texcoord(p);
    vec3 q = transform * vec3(p, 1.0);
    gl_Position = vec4(q.xy, 0.0, 1.0);
}
