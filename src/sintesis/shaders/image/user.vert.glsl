// The vertex stage of a reader's fragment shader (passes/image/user_shader.py): the full-screen
// triangle, handing over this pixel's centre in [0, 1]^2 under the book's name
// (coordenadaTextura, Listings 9.2 and 9.3) and sintesis's (v_texcoord). t = 0 is the first row
// of the image, which is its top (numpy's row 0).
#include "common/fullscreen.glsl"

out vec2 coordenadaTextura;
out vec2 v_texcoord;

void main()
{
    vec2 p = fullscreen_position();
    coordenadaTextura = fullscreen_texcoord(p);
    v_texcoord = coordenadaTextura;
    gl_Position = vec4(p, 0.0, 1.0);
}
