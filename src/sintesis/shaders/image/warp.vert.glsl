// Warping with a polygon mesh (section 9.4, Figure 9.5): a grid of vertices
// whose positions have been displaced, while their texture coordinates stay
// where the grid put them, so the image is stretched with the mesh.
// Positions are in pixels (x right, y along the image's rows).

in vec2 in_position;
in vec2 in_texcoord;
out vec2 v_texcoord;

uniform vec2 size;  // output size in pixels

void main()
{
    v_texcoord = in_texcoord;
    gl_Position = vec4(in_position / size * 2.0 - 1.0, 0.0, 1.0);
}
