#version 330 core
// The floor's vertex shader: one model matrix per draw (uniforms), eye-space outputs.
in vec3 in_position;
in vec3 in_normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normal_matrix;

out vec3 v_normal;
out vec3 v_position;

void main() {
    vec4 P = view * model * vec4(in_position, 1.0);
    v_position = P.xyz;
    v_normal = normal_matrix * in_normal;
    gl_Position = projection * P;
}
