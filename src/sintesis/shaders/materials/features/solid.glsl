// Solid textures (section 8.3, Listing 8.4): the colour of a point comes from a 3D noise texture
// read with the object-space position, scaled by S1 (frequency) and S2 (amplitude):
//     vec4 valor = texture(madera, coordVertice * S1) * S2;
// wood and marble are written in common/solid_textures.glsl; "noise" mixes two colours by the
// noise value itself.
#ifndef SINTESIS_SOLID_FEATURE
#define SINTESIS_SOLID_FEATURE

#include "common/solid_textures.glsl"

#define SOLID_WOOD 0
#define SOLID_MARBLE 1
#define SOLID_NOISE 2

uniform int solid_kind;
uniform float solid_s1;
uniform float solid_s2;
uniform vec3 solid_colors[2];

vec3 solid_color(vec3 p)
{
    if (solid_kind == SOLID_WOOD) return wood(p, solid_s1, solid_s2);
    if (solid_kind == SOLID_MARBLE) return marble(p, solid_s1, solid_s2);
    float v = clamp(noise3(p * solid_s1) * solid_s2, 0.0, 1.0);
    return mix(solid_colors[0], solid_colors[1], v);
}

#endif
