// The vertex stage of a reader's fragment shader that reads `in vec4 color` (Listing 9.1): the
// fragment's colour as glDrawPixels would give it. One point per pixel, drawn with
// sintesis_size.x * sintesis_size.y vertices and no vertex buffer: vertex i is pixel
// (i mod width, i div width), placed on that pixel's centre with size 1, so it makes exactly
// one fragment, whose colour is the input's texel there, read unfiltered (texelFetch).
// The texture coordinates of the full-screen stage (image/user.vert.glsl) come along.

uniform sampler2D sintesis_pixels;  // the first input image
uniform ivec2 sintesis_size;        // its width and height

out vec4 color;
out vec2 coordenadaTextura;
out vec2 v_texcoord;

void main()
{
    ivec2 pixel = ivec2(gl_VertexID % sintesis_size.x, gl_VertexID / sintesis_size.x);
    color = texelFetch(sintesis_pixels, pixel, 0);
    coordenadaTextura = (vec2(pixel) + 0.5) / vec2(sintesis_size);
    v_texcoord = coordenadaTextura;
    gl_Position = vec4(coordenadaTextura * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 1.0;  // program point size is on by default (gl/state.py)
}
