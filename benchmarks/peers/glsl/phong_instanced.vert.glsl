#version 330 core
// The floor's instanced vertex shader: model and normal matrices are per-instance attributes.
in vec3 in_position;
in vec3 in_normal;
in mat4 inst_model;
in mat3 inst_normal;

uniform mat4 view;
uniform mat4 projection;

out vec3 v_normal;
out vec3 v_position;

void main() {
    vec4 P = view * inst_model * vec4(in_position, 1.0);
    v_position = P.xyz;
    v_normal = inst_normal * in_normal;
    gl_Position = projection * P;
}
