// Weighted blended OIT, last step: one triangle over the viewport.
#include "passes/fullscreen.glsl"

void main()
{
    gl_Position = vec4(fullscreen_vertex(), 0.0, 1.0);
}
