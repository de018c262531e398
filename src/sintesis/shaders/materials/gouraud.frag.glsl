#include "common/output.glsl"
#include "common/texturing.glsl"

#ifdef FLAT
flat in vec3 v_color;
#else
in vec3 v_color;
#endif
in vec2 v_texcoord;

uniform float alpha;

out vec4 frag_color;

void main() {
    frag_color = encode_output(vec4(v_color * texture_color(v_texcoord), alpha));
}
