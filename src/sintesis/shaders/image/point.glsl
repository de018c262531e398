// The per-pixel effects of section 9.1 as functions of a colour and four parameters,
// so a chain can apply several in one pass instead of one pass each (passes/image/fusion.py):
// a run of them, or those before and after a convolution, which applies the ones before
// to every tap it reads. POINT_STEPS, PRE_STEPS and POST_STEPS are set by the application.
//
// stored() is what writing to the chain's intermediate image and reading it back does
// (STORAGE_8BIT: RGBA8, rounded to the nearest of 256 levels), so the fused pass gives
// the pixels the separate passes give.
#ifndef IMAGE_POINT
#define IMAGE_POINT

vec4 brightness(vec4 c, vec4 p) { return vec4(c.rgb * p.x, c.a); }              // Listing 9.1, p.x = alpha
vec4 negative(vec4 c, vec4 p) { return vec4(1.0 - c.rgb, c.a); }                // section 9.1.2
vec4 grayscale(vec4 c, vec4 p) { return vec4(vec3(dot(c.rgb, p.xyz)), c.a); }  // section 9.1.3, p.xyz = weights

#ifdef STORAGE_8BIT
vec4 stored(vec4 c) { return roundEven(clamp(c, 0.0, 1.0) * 255.0) / 255.0; }  // ties to even, as GL drivers store
#else
vec4 stored(vec4 c) { return c; }
#endif

#ifdef POINT_STEPS
uniform vec4 point_params[POINT_STEPS];  // step i's parameters
#endif

#endif
