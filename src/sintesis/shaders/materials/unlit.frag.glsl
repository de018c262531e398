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

in vec4 v_color;
#include "common/texcoord_in.glsl"
out vec4 frag_color;

void main() {
#ifdef LATTICE
    lattice_discard(UV);  // Listing 8.3
#endif
    vec3 c = v_color.rgb * texture_color(UV);
#ifdef SOLID_TEXTURE
    c *= solid_color(v_object);
#endif
    frag_color = encode_output(vec4(c, v_color.a));
#ifdef OIT_PASS
    frag_color = oit_output(frag_color);
#endif
}
