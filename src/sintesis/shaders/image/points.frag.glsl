// Several per-pixel effects of section 9.1 in one pass (point.glsl): PRE_STEPS applies them
// in order to this pixel's colour, as stored() intermediates would hold it between them.

#include "common.glsl"
#include "point.glsl"

#ifndef PRE_STEPS
#define PRE_STEPS  // no steps: a copy
#endif

void main()
{
    vec4 c = texture(image, v_texcoord);
    PRE_STEPS
    frag_color = c;
}
