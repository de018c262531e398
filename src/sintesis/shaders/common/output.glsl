// Output encoding: the book works in linear colour; sRGB output is an option.
// SRGB_OUTPUT (0 or 1) fixes the choice when the program is built; without it, it is a uniform.
#ifdef SRGB_OUTPUT
const bool srgb_output = SRGB_OUTPUT != 0;
#else
uniform bool srgb_output;
#endif

vec4 encode_output(vec4 c) {
    if (!srgb_output) return c;
    vec3 x = clamp(c.rgb, 0.0, 1.0);
    vec3 lo = x * 12.92;
    vec3 hi = 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055;
    return vec4(mix(lo, hi, step(vec3(0.0031308), x)), c.a);
}
