// Particle appearance: colour over life times the particle's tint, shaped by
// the sprite (square, round, soft disc) and an optional texture.
#include "common/output.glsl"

in vec4 v_color;   // colour over life times the tint
#ifndef POINTS
in vec2 v_uv;      // the square's corner in [0, 1]² (points use gl_PointCoord)
#endif
#ifdef WAVE
in float v_shade;  // waving flags: brightness of the ripples
#endif

uniform int sprite;  // 0 square, 1 round, 2 soft
#ifdef TEXTURED
uniform sampler2D sprite_texture;
#endif

out vec4 frag_color;

void main() {
#ifdef POINTS
    vec2 uv = vec2(gl_PointCoord.x, 1.0 - gl_PointCoord.y);
#else
    vec2 uv = v_uv;
#endif
    vec4 c = v_color;
#ifdef WAVE
    c.rgb *= v_shade;
#endif
    float r = length(uv - 0.5) * 2.0;
    if (sprite == 1 && r > 1.0) discard;
    if (sprite == 2) {
        float k = clamp(1.0 - r * r, 0.0, 1.0);
        c.a *= k * k;
    }
#ifdef TEXTURED
    c *= texture(sprite_texture, uv);
#endif
    if (c.a <= 0.0) discard;
    frag_color = encode_output(c);
}
