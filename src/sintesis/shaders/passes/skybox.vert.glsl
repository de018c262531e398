// A skybox (section 8.1): the cube map seen from its centre behind everything. Each pixel looks
// up the direction of its view ray, computed from the inverse of projection · rotation(view):
// the camera's position does not matter, only where it looks.
#include "common/fullscreen.glsl"

uniform mat4 inverse_view_projection;  // inverse(projection · view without translation)

out vec3 v_direction;

void main()
{
    vec2 p = fullscreen_position();
    vec4 far = inverse_view_projection * vec4(p, 1.0, 1.0);
    v_direction = far.xyz / far.w;
    gl_Position = vec4(p, 1.0, 1.0);
}
