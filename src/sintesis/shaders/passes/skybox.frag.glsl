#include "common/output.glsl"

uniform samplerCube environment_map;

in vec3 v_direction;
out vec4 frag_color;

void main()
{
    frag_color = encode_output(vec4(texture(environment_map, v_direction).rgb, 1.0));
}
