// Chapters 1–4: transform the vertex (Listing 1.2 plus the model-view-projection
// of chapter 4) and pass a flat or per-vertex colour through (Exercise 2.3).
in vec3 in_position;
in vec4 in_color;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec4 color;
uniform bool use_vertex_color;
uniform float point_size;

out vec4 v_color;

void main() {
    v_color = use_vertex_color ? vec4(in_color.rgb, in_color.a * color.a) : color;
    gl_PointSize = point_size;
    gl_Position = projection * view * model * vec4(in_position, 1.0);
}
