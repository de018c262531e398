// Convolution with an m x n filter (eq 9.1, Listing 9.3, Exercise 9.2).
//
// The application computes, once, the offset of every tap in texture units
// (dx / width, dy / height: one texel is 1/width, not 1/(width - 1), because
// we sample texel centres) and its weight, already divided by any
// normalisation, and drops the taps whose weight is zero. The centre texel
// is read once, for its weight and for its opacity; KERNEL_SIZE, the number
// of other taps, is set by the application with a #define, so one file
// serves every filter size. A separable filter is run as two passes of this
// shader, a row of taps and then a column.
//
// Outside the image the texture's wrap mode decides what is read, as in
// section 6.2.2: clamp to the edge, repeat, or mirrored repeat. The filter
// acts on the colour; the opacity of the centre pixel is kept.
//
// A chain may fuse per-pixel effects into this pass (point.glsl): PRE_STEPS on every
// texel read, as if they had run over the whole image first, and POST_STEPS on the result.

#include "common.glsl"
#include "point.glsl"

#ifdef PRE_STEPS
vec4 source(vec2 uv)
{
    vec4 c = texture(image, uv);
    PRE_STEPS
    return c;
}
#else
#define source(uv) texture(image, uv)
#endif

#ifndef KERNEL_SIZE
#define KERNEL_SIZE 8
#endif

uniform float center_weight;
#if KERNEL_SIZE > 0
uniform vec2 offsets[KERNEL_SIZE];
uniform float weights[KERNEL_SIZE];
#endif

void main()
{
    vec4 center = source(v_texcoord);
    vec3 sum = center.rgb * center_weight;
#if KERNEL_SIZE > 0
    for (int i = 0; i < KERNEL_SIZE; i++)
    {
        vec4 texel = source(v_texcoord + offsets[i]);
        sum += texel.rgb * weights[i];
    }
#endif
    vec4 c = vec4(sum, center.a);
#ifdef POST_STEPS
    POST_STEPS
#endif
    frag_color = c;
}
