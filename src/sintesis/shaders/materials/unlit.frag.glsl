#include "common/output.glsl"
#include "common/texturing.glsl"
#ifdef LATTICE
#include "materials/features/lattice.glsl"
#endif
#ifdef SOLID_TEXTURE
#include "materials/features/solid.glsl"
in vec3 v_object;
#endif
#ifdef OIT_PASS
#include "passes/oit_output.glsl"
#endif
#if defined(ANIMATE_WOBBLE) || defined(ANIMATE_NOISE3D) || defined(ANIMATE_DISPLACE)
#include "materials/features/animate_fragment.glsl"
#endif

in vec4 v_color;
#include "common/texcoord_in.glsl"
out vec4 frag_color;

void main() {
    vec2 uv = UV;
#ifdef ANIMATE_WOBBLE
    uv = animate_wobble_uv(uv);  // section 12.1: the image on the surface ripples
#endif
#ifdef LATTICE
    lattice_discard(uv);  // Listing 8.3
#endif
    vec3 c = v_color.rgb;
#ifdef ANIMATE_NOISE3D
    c *= animate_noise3d_color();  // a moving 3D texture (section 12.1)
#endif
    c *= texture_color(uv);
#ifdef SOLID_TEXTURE
    c *= solid_color(v_object);
#endif
    frag_color = encode_output(vec4(c, v_color.a));
#ifdef OIT_PASS
    frag_color = oit_output(frag_color);
#endif
}
