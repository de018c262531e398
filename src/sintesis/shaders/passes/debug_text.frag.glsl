// Teaching overlays: a glyph of the built-in font (textures/font.py). The atlas's first channel
// is the glyph, the second the glyph grown by one texel: its halo, drawn in the halo colour so
// the label reads over any background. Texels are fetched whole (no filtering).

uniform sampler2D atlas;
uniform int atlas_height;  // the atlas is stored bottom row first: texel rows count from the top here

in vec2 v_texel;
flat in vec3 v_color;
flat in vec4 v_halo;
out vec4 frag_color;

void main()
{
    ivec2 t = ivec2(floor(v_texel));
    vec2 g = texelFetch(atlas, ivec2(t.x, atlas_height - 1 - t.y), 0).rg;
    if (g.r > 0.5)
        frag_color = vec4(v_color, 1.0);
    else if (g.g > 0.5 && v_halo.a > 0.5)
        frag_color = vec4(v_halo.rgb, 1.0);
    else
        discard;
}
