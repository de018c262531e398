// Solid textures from the noise volume (section 8.3, Figures 8.3 and 8.4).
// p is the object-space point; as in the book, s1 scales the coordinates that read the noise
// (frequency) and s2 scales the value read (amplitude):
//     vec4 valor = texture(madera, coordVertice * S1) * S2;
// sintesis.textures.solid.wood / marble compute the same colours in numpy (the GL tests compare).
#ifndef SINTESIS_COMMON_SOLID_TEXTURES
#define SINTESIS_COMMON_SOLID_TEXTURES

#include "common/noise.glsl"

const vec3 LIGHT_WOOD = vec3(0.80, 0.56, 0.32);
const vec3 DARK_WOOD = vec3(0.42, 0.24, 0.10);
const vec3 GRAIN_SCALE = vec3(6.0, 0.75, 6.0);   // long grain streaks along the trunk (y)
const vec3 MARBLE_BASE = vec3(0.93, 0.92, 0.88);
const vec3 MARBLE_VEIN = vec3(0.22, 0.24, 0.32);
const int TURBULENCE_OCTAVES = 3;

// Rings around the y axis, `rings` per unit of distance, displaced by the noise.
vec3 wood(vec3 p, float s1, float s2, float rings, vec3 light, vec3 dark)
{
    float r = length(p.xz) * rings + s2 * noise3(p * s1);
    float tri = abs(2.0 * fract(r) - 1.0);          // 0 in the middle of a ring, 1 at its edge
    float band = tri * tri * tri;
    float grain = noise3(p * s1 * GRAIN_SCALE);
    float shade = 0.88 + 0.24 * (grain - 0.5);
    return clamp(mix(light, dark, band) * shade, 0.0, 1.0);
}

vec3 wood(vec3 p, float s1, float s2)
{
    return wood(p, s1, s2, 6.0, LIGHT_WOOD, DARK_WOOD);
}

// Veins across x, `veins` per unit: where sin(x + turbulence) crosses zero (Perlin's marble).
vec3 marble(vec3 p, float s1, float s2, float veins, vec3 base, vec3 vein)
{
    float t = turbulence3(p * s1, TURBULENCE_OCTAVES);
    float k = 1.0 - abs(sin(3.14159265359 * (p.x * veins + s2 * t)));
    k = k * k * k;
    return clamp(mix(base, vein, k), 0.0, 1.0);
}

vec3 marble(vec3 p, float s1, float s2)
{
    return marble(p, s1, s2, 1.5, MARBLE_BASE, MARBLE_VEIN);
}

#endif
