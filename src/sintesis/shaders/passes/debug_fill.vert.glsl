// Teaching overlays: the faces of a view volume, shaded with an opacity (clip coordinates from the CPU).

in vec4 in_position;
in vec4 in_color;

out vec4 v_color;

void main()
{
    gl_Position = in_position;
    v_color = in_color;
}
