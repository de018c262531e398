// Per-object transforms: uniforms for one draw, or per-instance attributes when
// the renderer draws many objects that share a mesh and a material in one call.
#ifndef COMMON_INSTANCING
#define COMMON_INSTANCING
#ifdef INSTANCED
in mat4 in_instance_model;   // model matrix of this instance
in mat3 in_instance_normal;  // normal matrix of view·model (Listing 3.1), per instance
#define MODEL in_instance_model
#define NORMAL_MATRIX in_instance_normal
#ifdef INSTANCE_MATERIAL
// Objects whose materials differ only in their Phong terms share a draw too: each instance
// brings its own (common/phong.glsl's Material), read by instance_material().
in vec3 in_instance_ka;
in vec3 in_instance_kd;
in vec4 in_instance_ks;  // rgb: ks, a: shininess
Material instance_material() { return Material(in_instance_ka, in_instance_kd, in_instance_ks.rgb, in_instance_ks.a); }
#endif
#else
uniform mat4 model;
uniform mat3 normal_matrix;  // of view·model (Listing 3.1)
#define MODEL model
#define NORMAL_MATRIX normal_matrix
#endif
#endif
