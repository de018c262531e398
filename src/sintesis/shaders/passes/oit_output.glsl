// Weighted blended order-independent transparency (McGuire and Bavoil, 2013), the fragment side.
// Every transparent fragment is drawn twice, with no sorting:
//   OIT_PASS 1: into the accumulation target, blended ONE, ONE:   Σ w·(α·C, α)
//   OIT_PASS 2: into the revealage target, blended ZERO, 1 − α:   Π (1 − α)
// The weight w falls with depth so nearer surfaces count more (the paper's eq. 10, written for
// the window depth z in [0, 1]); passes/oit_composite then divides and blends over the opaque image.
#ifndef SINTESIS_OIT_OUTPUT
#define SINTESIS_OIT_OUTPUT

float oit_weight(float z, float a)
{
    return clamp(pow(min(1.0, a * 10.0) + 0.01, 3.0) * 1e8 * pow(1.0 - z * 0.9, 3.0), 1e-2, 3e3);
}

vec4 oit_output(vec4 c)
{
#if OIT_PASS == 1
    return vec4(c.rgb * c.a, c.a) * oit_weight(gl_FragCoord.z, c.a);
#else
    return vec4(c.a);
#endif
}

#endif
