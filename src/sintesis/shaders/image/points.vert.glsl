// The shared full-screen rectangle.
#include "fullscreen.vert.glsl"
