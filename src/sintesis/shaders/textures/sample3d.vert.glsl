#include "textures/fullscreen.glsl"
