// Bump mapping (section 8.4, Figures 8.5 and 8.6): the normal is perturbed, the geometry is not.
// The perturbed normal is built in tangent space (x along +s, y along +t, z along N) by one of
//   BUMP_KIND 0  noise:      the slope of a noise height field read from bump_map (r)
//   BUMP_KIND 1  normal map: a tangent-space normal stored in bump_map as rgb = (n + 1) / 2
//   BUMP_KIND 2  algorithm:  hemispherical bumps on a grid of the texture coordinates
// and brought to eye space with the tangent frame (T, B = w·(N × T), N) of the vertex.
#ifndef SINTESIS_BUMP
#define SINTESIS_BUMP

uniform sampler2D bump_map;
uniform vec2 bump_repeat;
uniform float bump_strength;
uniform float bump_scale;   // noise: lattice cells across bump_map (slopes are per cell)
uniform float bump_radius;  // algorithm: bump radius in cell units (≤ 0.5)

vec3 bump_tangent_normal(vec2 st)
{
    vec2 uv = st * bump_repeat;
#if BUMP_KIND == 0
    vec2 texel = 1.0 / vec2(textureSize(bump_map, 0));
    float ds = texture(bump_map, uv + vec2(texel.x, 0.0)).r - texture(bump_map, uv - vec2(texel.x, 0.0)).r;
    float dt = texture(bump_map, uv + vec2(0.0, texel.y)).r - texture(bump_map, uv - vec2(0.0, texel.y)).r;
    vec2 slope = vec2(ds / (2.0 * texel.x), dt / (2.0 * texel.y)) / bump_scale;   // dh per lattice cell
    return normalize(vec3(-bump_strength * slope, 1.0));
#elif BUMP_KIND == 1
    vec3 n = texture(bump_map, uv).rgb * 2.0 - 1.0;
    return normalize(vec3(n.xy * bump_strength, n.z));
#else
    vec2 p = fract(uv) - 0.5;
    float d2 = dot(p, p);
    float r2 = bump_radius * bump_radius;
    if (d2 >= r2) return vec3(0.0, 0.0, 1.0);
    return normalize(vec3(p * bump_strength, sqrt(r2 - d2)));   // the normal of a spherical cap
#endif
}

// N, T: eye-space normal and tangent; w: the tangent's handedness.
vec3 bump_normal(vec3 N, vec3 T, float w, vec2 st)
{
    T = normalize(T - N * dot(N, T));
    vec3 B = w * cross(N, T);
    vec3 n = bump_tangent_normal(st);
    return normalize(T * n.x + B * n.y + N * n.z);
}

#endif
