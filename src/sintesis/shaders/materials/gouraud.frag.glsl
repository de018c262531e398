#include "common/output.glsl"
#include "common/texturing.glsl"
#ifdef LATTICE
#include "materials/features/lattice.glsl"
#endif
#ifdef OIT_PASS
#include "passes/oit_output.glsl"
#endif

#ifdef FLAT
flat in vec3 v_color;
#else
in vec3 v_color;
#endif
#include "common/texcoord_in.glsl"

uniform float alpha;

out vec4 frag_color;

void main() {
#ifdef LATTICE
    lattice_discard(UV);  // Listing 8.3
#endif
    frag_color = encode_output(vec4(v_color * texture_color(UV), alpha));
#ifdef OIT_PASS
    frag_color = oit_output(frag_color);
#endif
}
