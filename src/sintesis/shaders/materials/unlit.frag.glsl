#include "common/output.glsl"
#include "common/texturing.glsl"

in vec4 v_color;
in vec2 v_texcoord;
out vec4 frag_color;

void main() {
    frag_color = encode_output(vec4(v_color.rgb * texture_color(v_texcoord), v_color.a));
}
