// One triangle that covers the whole viewport, made from gl_VertexID alone (3 vertices, no
// vertex buffer): corners (-1, -1), (3, -1), (-1, 3) in normalised device coordinates. The
// viewport is the part of it inside [-1, 1]^2, so no fragment is drawn twice and there is
// no diagonal seam, as there is between the two triangles of a rectangle.
#ifndef SINTESIS_FULLSCREEN_TRIANGLE
#define SINTESIS_FULLSCREEN_TRIANGLE

vec2 fullscreen_position()
{
    return vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1)) - 1.0;
}

// The texture coordinate that goes with a position: (0, 0) at the viewport's lower left
// corner, (1, 1) at its upper right, so a fragment gets its centre, (x + 0.5) / width.
vec2 fullscreen_texcoord(vec2 position)
{
    return position * 0.5 + 0.5;
}

#endif
