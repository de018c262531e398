// Teaching overlays (C13.7): a line segment drawn as a quad `width` pixels wide.
// Each vertex knows its own end of the segment and the other end, both in clip coordinates
// (clipped to the near plane on the CPU). It moves sideways, perpendicular to the segment as
// it appears on the screen, by half the width, and back past its end by half the width (a
// square cap), so a line is as wide at every angle and its end point is always covered.

in vec4 in_this;    // this end, clip coordinates
in vec4 in_other;   // the other end, clip coordinates
in float in_side;   // +1 or -1: which edge of the quad
in vec3 in_color;

uniform vec2 viewport_size;  // pixels
uniform float half_width;    // pixels

out vec3 v_color;

void main()
{
    vec2 a = in_this.xy / in_this.w;
    vec2 b = in_other.xy / in_other.w;
    vec2 d = (b - a) * viewport_size * 0.5;  // the segment on the screen, in pixels
    float len = length(d);
    d = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 n = vec2(-d.y, d.x);
    vec2 offset = (n * in_side - d) * half_width;  // pixels
    gl_Position = in_this + vec4(offset / (viewport_size * 0.5) * in_this.w, 0.0, 0.0);
    v_color = in_color;
}
