#include "common/phong.glsl"
#include "common/output.glsl"
#include "common/texturing.glsl"
#include "common/switches.glsl"
// Techniques of chapters 7–8, each selected by a #define (passes/ and materials/features/).
#ifdef LATTICE
#include "materials/features/lattice.glsl"
#endif
#ifdef SOLID_TEXTURE
#include "materials/features/solid.glsl"
in vec3 v_object;
#endif
#ifdef BUMP
#include "materials/features/bump.glsl"
in vec3 v_tangent;
in float v_handedness;
#endif
#ifdef DISPLACEMENT
#include "materials/features/displaced_normal.glsl"
#endif
#ifdef ENVIRONMENT
#include "materials/features/environment.glsl"
#endif
#ifdef SHADOW_MAP
#include "passes/shadow_sampling.glsl"
#endif
#ifdef OIT_PASS
#include "passes/oit_output.glsl"
#endif
#if defined(ANIMATE_WOBBLE) || defined(ANIMATE_NOISE3D) || defined(ANIMATE_DISPLACE)
#include "materials/features/animate_fragment.glsl"
#endif

in vec3 v_normal;
in vec3 v_position;
#if HAS_VERTEX_COLOR
in vec3 v_color;
#define VERTEX_COLOR_RGB v_color
#else
#define VERTEX_COLOR_RGB vec3(1.0)
#endif
#include "common/texcoord_in.glsl"

uniform float alpha;
#ifdef INSTANCE_MATERIAL
flat in vec3 v_ka;
flat in vec3 v_kd;
flat in vec4 v_ks;
#endif

out vec4 frag_color;

void main() {
#ifdef INSTANCE_MATERIAL
    material = Material(v_ka, v_kd, v_ks.rgb, v_ks.a);
#endif
    vec2 uv = UV;
#ifdef ANIMATE_WOBBLE
    uv = animate_wobble_uv(uv);  // section 12.1: the image on the surface ripples
#endif
#ifdef LATTICE
    lattice_discard(uv);  // Listing 8.3
#endif
    vec3 N = normalize(v_normal);
#ifdef DISPLACEMENT
    N = displaced_normal(v_position, N);
#endif
    if (double_sided && !gl_FrontFacing) N = -N;  // light the back of an open surface
#ifdef ANIMATE_DISPLACE
    N = animate_displaced_normal(N);
#endif
#ifdef BUMP
    N = bump_normal(N, v_tangent, v_handedness, uv);
#endif
    vec3 V = view_vector(v_position);
    vec3 kd = use_vertex_color ? VERTEX_COLOR_RGB : material.kd;
#ifdef ANIMATE_NOISE3D
    kd *= animate_noise3d_color();  // a moving 3D texture (section 12.1)
#endif
    kd *= texture_color(uv);
#ifdef SOLID_TEXTURE
    kd *= solid_color(v_object);
#endif
    vec3 c = phong(N, V, v_position, kd);
#ifdef SHADOW_MAP
    c -= (1.0 - shadow_visibility(v_position)) * direct_light(shadow_light, N, V, v_position, kd);
#endif
#ifdef ENVIRONMENT
    c = mix(c, environment_color(N, v_position), environment_amount);
#endif
    frag_color = encode_output(vec4(c, alpha));
#ifdef OIT_PASS
    frag_color = oit_output(frag_color);
#endif
}
