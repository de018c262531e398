// Listing 10.3's "draw the scene with flat colours": the same transforms as
// the image, nothing else. Copies of an instanced draw are spread by
// instance_step (zero for a plain object) and tell themselves apart by
// gl_InstanceID. With INSTANCED, many objects that share a mesh are drawn in
// one call instead: each instance is an object, with its own model matrix and
// ID (render/picking.py), and counts as instance 0 of itself.
in vec3 in_position;

#ifdef INSTANCED
in mat4 in_instance_model;
in uint in_instance_id;
flat out uint v_object_id;
#define MODEL in_instance_model
#else
uniform mat4 model;
#define MODEL model
#endif
uniform mat4 view;
uniform mat4 projection;
uniform float point_size;
uniform vec3 instance_step;

flat out int v_instance;

void main() {
#ifdef INSTANCED
    v_instance = 0;
    v_object_id = in_instance_id;
    vec3 p = in_position;
#else
    v_instance = gl_InstanceID;
    vec3 p = in_position + instance_step * float(gl_InstanceID);
#endif
    gl_PointSize = point_size;
    gl_Position = projection * view * MODEL * vec4(p, 1.0);
}
