// Gouraud shading (Listing 5.2): lighting evaluated per vertex, the colour interpolated.
// With FLAT defined (flat shading) the provoking vertex's colour fills the face; its normal is the
// face's, as every vertex of a flat material's mesh carries its triangle's (Mesh.flat_shaded).
#include "common/phong.glsl"
#include "common/texturing.glsl"
#include "common/switches.glsl"

#include "common/instancing.glsl"
#include "passes/clip_plane.glsl"

in vec3 in_position;
in vec3 in_normal;
in vec4 in_color;
in vec2 in_texcoord;

uniform mat4 view;
uniform mat4 projection;

#ifdef FLAT
flat out vec3 v_color;
#else
out vec3 v_color;
#endif
#if HAS_TEXCOORD
out vec2 v_texcoord;
#endif

void main() {
#ifdef INSTANCE_MATERIAL
    material = instance_material();
#endif
    vec4 W = MODEL * vec4(in_position, 1.0);
    apply_clip_plane(W);
    vec4 P = view * W;
    vec3 N = normalize(NORMAL_MATRIX * in_normal);
    vec3 V = view_vector(P.xyz);
    vec3 kd = use_vertex_color ? in_color.rgb : material.kd;
    v_color = phong(N, V, P.xyz, kd);
#if HAS_TEXCOORD
    v_texcoord = texcoord_transform(in_texcoord, in_position);
#endif
    gl_Position = projection * P;
}
