// Shadow mapping, first pass: the scene seen from the light, depth only.
#include "common/instancing.glsl"

in vec3 in_position;

uniform mat4 view;        // the light's
uniform mat4 projection;  // the light's

void main()
{
    gl_Position = projection * view * MODEL * vec4(in_position, 1.0);
}
