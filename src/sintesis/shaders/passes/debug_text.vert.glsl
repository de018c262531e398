// Teaching overlays: one character of a label, a screen-aligned quad.
// The label's anchor (a 3D point, in clip coordinates) is projected and snapped to the pixel
// it falls in; each corner sits a whole number of pixels from it, so every texel of the 5×7
// font covers exactly size × size pixels and the glyphs stay sharp.

in vec4 in_anchor;  // the label's point, clip coordinates
in vec2 in_offset;  // this corner, pixels from the anchor's pixel (y up)
in vec2 in_texel;   // this corner in the glyph atlas, texels (y down, from the atlas's top row)
in vec3 in_color;
in vec4 in_halo;    // rgb, and a = 1 to draw the halo

uniform vec2 viewport_size;

out vec2 v_texel;
flat out vec3 v_color;
flat out vec4 v_halo;

void main()
{
    vec2 ndc = in_anchor.xy / in_anchor.w;
    vec2 pixel = floor((ndc * 0.5 + 0.5) * viewport_size) + in_offset;
    gl_Position = vec4(pixel / viewport_size * 2.0 - 1.0, 0.0, 1.0);
    v_texel = in_texel;
    v_color = in_color;
    v_halo = in_halo;
}
