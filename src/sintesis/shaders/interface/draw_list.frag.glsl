// A user interface's triangles: the vertex colour times the texture (the font atlas: a glyph is
// its alpha; a plain fill samples a white texel), blended over the frame by the caller's state.

uniform sampler2D atlas;

in vec2 v_uv;
in vec4 v_color;
out vec4 frag_color;

void main()
{
    frag_color = v_color * texture(atlas, v_uv);
}
