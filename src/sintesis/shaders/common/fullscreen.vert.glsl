// The shared vertex stage of every program that runs its fragment shader once per pixel
// (the image effects of chapter 9, the texture tests): the viewport-covering triangle of
// common/fullscreen.glsl, with the texture coordinate the fragment shaders read as v_texcoord.
// ShaderLibrary uses it for a program that has no NAME.vert.glsl of its own; draw it with
// sintesis.gl.fullscreen.Fullscreen.
#include "common/fullscreen.glsl"

out vec2 v_texcoord;

void main()
{
    vec2 p = fullscreen_position();
    v_texcoord = fullscreen_texcoord(p);
    gl_Position = vec4(p, 0.0, 1.0);
}
