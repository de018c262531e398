#include "common/phong.glsl"
#include "common/output.glsl"
#include "common/texturing.glsl"

in vec3 v_normal;
in vec3 v_position;
in vec3 v_color;
in vec2 v_texcoord;

uniform bool use_vertex_color;
uniform bool double_sided;
uniform float alpha;

out vec4 frag_color;

void main() {
    vec3 N = normalize(v_normal);
    if (double_sided && !gl_FrontFacing) N = -N;  // light the back of an open surface
    vec3 V = view_vector(v_position);
    vec3 kd = (use_vertex_color ? v_color : material.kd) * texture_color(v_texcoord);
    frag_color = encode_output(vec4(phong(N, V, v_position, kd), alpha));
}
