// Phong shading (Listing 5.3): normal and position interpolated, lighting per fragment.
#include "common/texturing.glsl"

#include "common/instancing.glsl"

in vec3 in_position;
in vec3 in_normal;
in vec4 in_color;
in vec2 in_texcoord;

uniform mat4 view;
uniform mat4 projection;

out vec3 v_normal;
out vec3 v_position;
out vec3 v_color;
out vec2 v_texcoord;

void main() {
    vec4 P = view * MODEL * vec4(in_position, 1.0);
    v_position = P.xyz;
    v_normal = NORMAL_MATRIX * in_normal;
    v_color = in_color.rgb;
    v_texcoord = texcoord_transform(in_texcoord, in_position);
    gl_Position = projection * P;
}
