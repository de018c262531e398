// Material switches. The renderer fixes each one when it builds an object's program
// (VERTEX_COLOR, DOUBLE_SIDED: 0 or 1, render/renderer.py), so the branch folds away and an
// unused colour is never passed from the vertex stage; a program built without the define
// reads the uniform instead.
#ifndef COMMON_SWITCHES
#define COMMON_SWITCHES

#ifdef VERTEX_COLOR
const bool use_vertex_color = VERTEX_COLOR != 0;
#define HAS_VERTEX_COLOR (VERTEX_COLOR != 0)
#else
uniform bool use_vertex_color;
#define HAS_VERTEX_COLOR 1
#endif

#ifdef DOUBLE_SIDED
const bool double_sided = DOUBLE_SIDED != 0;
#else
uniform bool double_sided;
#endif

#endif
