// A user clip plane for the mirrored scene (section 7.2): only what lies on the viewer's side of
// the mirror is reflected. The reflection pass sets clip_plane and enables GL_CLIP_DISTANCE0.
// Every other draw gets clip_plane = 0 (a distance of 0 is never clipped): some drivers (Mesa's
// llvmpipe) clip by a written gl_ClipDistance even while GL_CLIP_DISTANCE0 is disabled.
#ifndef SINTESIS_CLIP_PLANE
#define SINTESIS_CLIP_PLANE

uniform vec4 clip_plane;  // (a, b, c, d) in world space: kept where a·x + b·y + c·z + d ≥ 0

void apply_clip_plane(vec4 world_position)
{
    gl_ClipDistance[0] = dot(clip_plane, world_position);
}

#endif
