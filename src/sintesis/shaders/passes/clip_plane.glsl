// A user clip plane for the mirrored scene (section 7.2): only what lies on the viewer's side of
// the mirror is reflected. The reflection pass defines CLIP_PLANE, sets clip_plane and enables
// GL_CLIP_DISTANCE0. Every other program is built without it: writing gl_ClipDistance costs a
// clip test per primitive (Mesa's llvmpipe clips by a written distance even while
// GL_CLIP_DISTANCE0 is disabled), so a program that does not clip does not write it.
#ifndef SINTESIS_CLIP_PLANE
#define SINTESIS_CLIP_PLANE

#ifdef CLIP_PLANE
uniform vec4 clip_plane;  // (a, b, c, d) in world space: kept where a·x + b·y + c·z + d ≥ 0
#endif

void apply_clip_plane(vec4 world_position)
{
#ifdef CLIP_PLANE
    gl_ClipDistance[0] = dot(clip_plane, world_position);
#endif
}

#endif
