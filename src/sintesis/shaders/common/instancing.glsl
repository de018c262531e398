// Per-object transforms: uniforms for one draw, or per-instance attributes when
// the renderer draws many objects that share a mesh and a material in one call.
#ifndef COMMON_INSTANCING
#define COMMON_INSTANCING
#ifdef INSTANCED
in mat4 in_instance_model;   // model matrix of this instance
in mat3 in_instance_normal;  // normal matrix of view·model (Listing 3.1), per instance
#define MODEL in_instance_model
#define NORMAL_MATRIX in_instance_normal
#else
uniform mat4 model;
uniform mat3 normal_matrix;  // of view·model (Listing 3.1)
#define MODEL model
#define NORMAL_MATRIX normal_matrix
#endif
#endif
