// Section 12.3 — the fragment stage of the particle program, not printed in
// the book: each particle is a soft round spot, its colour fading from the
// centre out, and a fragment of nothing is discarded.

#include "common/output.glsl"  // encode_output: [render] output = "srgb" or linear

in vec4 colorParticula;
#ifndef POINTS
in vec2 coordTextura;
#endif
out vec4 colorFragmento;

void main()
{
#ifdef POINTS
    vec2 p = 2.0 * gl_PointCoord - 1.0;  // the point sprite in [-1, 1]²
#else
    vec2 p = 2.0 * coordTextura - 1.0;
#endif
    float k = clamp(1.0 - dot(p, p), 0.0, 1.0);
    vec4 color = vec4(colorParticula.rgb, colorParticula.a * k * k);
    if (color.a <= 0.0) discard;
    colorFragmento = encode_output(color);
}
