// Phong shading (Listing 5.3): normal and position interpolated, lighting per fragment.
#include "common/phong.glsl"
#include "common/texturing.glsl"
#include "common/switches.glsl"

#include "common/instancing.glsl"
#include "passes/clip_plane.glsl"
#ifdef DISPLACEMENT
#include "materials/features/displacement.glsl"
#endif
#if defined(ANIMATE_DISPLACE) || defined(ANIMATE_NOISE3D)
#include "materials/features/animate_vertex.glsl"
#endif

in vec3 in_position;
in vec3 in_normal;
in vec4 in_color;
in vec2 in_texcoord;

uniform mat4 view;
uniform mat4 projection;

out vec3 v_normal;
out vec3 v_position;
#if HAS_VERTEX_COLOR
out vec3 v_color;
#endif
#if HAS_TEXCOORD
out vec2 v_texcoord;
#endif
#ifdef SOLID_TEXTURE
out vec3 v_object;     // object-space position: the solid texture's coordinates (Listing 8.4)
#endif
#ifdef INSTANCE_MATERIAL
flat out vec3 v_ka;
flat out vec3 v_kd;
flat out vec4 v_ks;  // rgb: ks, a: shininess
#endif
#ifdef BUMP
in vec4 in_tangent;    // xyz: direction of +s, w: handedness (geometry/tangents.py)
out vec3 v_tangent;
out float v_handedness;
#endif

void main() {
    vec3 p = in_position;
#ifdef DISPLACEMENT
    p = displace(p, in_normal, in_texcoord);  // section 8.5: along the normal, by the map
#endif
#ifdef ANIMATE_DISPLACE
    p = animate_displace(p, in_normal, in_texcoord);  // Listing 12.1: along the normal, by moving noise
    v_base = (view * MODEL * vec4(in_position, 1.0)).xyz;
    v_noise_uv = in_texcoord;
#endif
#ifdef ANIMATE_NOISE3D
    v_anim_object = in_position;
#endif
    vec4 W = MODEL * vec4(p, 1.0);
    apply_clip_plane(W);
    vec4 P = view * W;
    v_position = P.xyz;
    v_normal = NORMAL_MATRIX * in_normal;
#if HAS_VERTEX_COLOR
    v_color = in_color.rgb;
#endif
#if HAS_TEXCOORD
    v_texcoord = texcoord_transform(in_texcoord, in_position);
#endif
#ifdef SOLID_TEXTURE
    v_object = p;
#endif
#ifdef BUMP
    v_tangent = mat3(view * MODEL) * in_tangent.xyz;
    v_handedness = determinant(mat3(MODEL)) < 0.0 ? -in_tangent.w : in_tangent.w;  // a mirror flips it
#endif
#ifdef INSTANCE_MATERIAL
    Material m = instance_material();
    v_ka = m.ka;
    v_kd = m.kd;
    v_ks = vec4(m.ks, m.shininess);
#endif
    gl_Position = projection * P;
}
