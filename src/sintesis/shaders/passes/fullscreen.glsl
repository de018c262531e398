// One triangle that covers the viewport, made from gl_VertexID alone (no vertex buffer):
// vertices (−1, −1), (3, −1), (−1, 3) in normalised device coordinates.
#ifndef SINTESIS_FULLSCREEN
#define SINTESIS_FULLSCREEN

vec2 fullscreen_vertex()
{
    return vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1)) - 1.0;
}

#endif
