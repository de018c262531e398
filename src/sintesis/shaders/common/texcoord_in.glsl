// The fragment stage's texture coordinate, UV: the interpolated one, or (0, 0) for a program
// built without them (TEXCOORD 0, common/texturing.glsl), whose vertex stage passes none.
#if HAS_TEXCOORD
in vec2 v_texcoord;
#define UV v_texcoord
#else
#define UV vec2(0.0)
#endif
