// A solid texture (wood or marble, section 8.3) at a per-pixel object-space point read from a
// float texture; how the GL tests and look-images evaluate common/solid_textures.glsl.
#include "common/solid_textures.glsl"

uniform sampler2D points;   // RGB32F, one object-space point per pixel
uniform int pattern;        // 0 wood, 1 marble
uniform float s1;
uniform float s2;

out vec4 frag_color;

void main()
{
    vec3 p = texelFetch(points, ivec2(gl_FragCoord.xy), 0).xyz;
    vec3 c = pattern == 0 ? wood(p, s1, s2) : marble(p, s1, s2);
    frag_color = vec4(c, 1.0);
}
