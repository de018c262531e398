// Morphing (section 9.4): one mesh on each image with the same topology.
// At time t every vertex is on its way from its place in image A to its
// place in image B; it carries both places as texture coordinates, so each
// image is sampled where that vertex sits in it.

in vec2 in_position_a;   // pixels in image A
in vec2 in_position_b;   // pixels in image B

out vec2 v_texcoord_a;
out vec2 v_texcoord_b;

uniform vec2 size;       // image size in pixels
uniform float t;         // 0 = image A, 1 = image B

void main()
{
    v_texcoord_a = in_position_a / size;
    v_texcoord_b = in_position_b / size;
    vec2 p = mix(in_position_a, in_position_b, t);
    gl_Position = vec4(p / size * 2.0 - 1.0, 0.0, 1.0);
}
