// Listing 10.3's "draw the scene with flat colours": the same transforms as
// the image, nothing else. Copies of an instanced draw are spread by
// instance_step (zero for a plain object) and tell themselves apart by
// gl_InstanceID.
in vec3 in_position;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform float point_size;
uniform vec3 instance_step;

flat out int v_instance;

void main() {
    v_instance = gl_InstanceID;
    vec3 p = in_position + instance_step * float(gl_InstanceID);
    gl_PointSize = point_size;
    gl_Position = projection * view * model * vec4(p, 1.0);
}
