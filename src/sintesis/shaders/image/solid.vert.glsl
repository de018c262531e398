// Flat 2-D geometry for the antialiasing figures (section 9.3): positions in
// pixels, y down the image.

in vec2 in_position;

uniform vec2 size;  // framebuffer size in pixels

void main()
{
    vec2 ndc = in_position / size * 2.0 - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
