#include "common/output.glsl"

in vec4 v_color;
out vec4 frag_color;

void main() {
    frag_color = encode_output(v_color);
}
