// A user interface's triangles (gl/draw_lists.py): positions in pixels from the top left, y down,
// as an immediate-mode toolkit lays them out; the orthographic map puts (0, 0) at the top left
// of the framebuffer and (width, height) at its bottom right.

in vec2 in_position;
in vec2 in_uv;
in vec4 in_color;

uniform vec2 display_size;

out vec2 v_uv;
out vec4 v_color;

void main()
{
    vec2 ndc = in_position / display_size * 2.0 - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
    v_uv = in_uv;
    v_color = in_color;
}
