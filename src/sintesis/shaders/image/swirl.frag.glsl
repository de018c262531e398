// Swirl (Figure 9.1): inside a circle the image is turned about the centre,
// most at the centre and not at all on the rim:
//
//     theta(r) = angle * (1 - r / radius)^2      for r < radius
//     source   = centre + R(theta) (p - centre)
//
// p, centre and radius are in pixels, so the circle is round on a
// non-square image. Outside the circle the image is left as it is.

#include "common.glsl"

uniform vec2 size;      // image size in pixels
uniform vec2 center;    // swirl centre in pixels
uniform float radius;   // in pixels
uniform float angle;    // radians, at the centre

void main()
{
    vec2 p = v_texcoord * size;
    vec2 d = p - center;
    float r = length(d);
    vec2 source = p;
    if (r < radius)
    {
        float falloff = 1.0 - r / radius;
        float theta = angle * falloff * falloff;
        float c = cos(theta);
        float s = sin(theta);
        source = center + mat2(c, s, -s, c) * d;
    }
    frag_color = texture(image, source / size);
}
