// Shadow mapping (beyond section 7.3: receivers that are not planes). The depth of the scene seen
// from the light is in shadow_map; a point is lit where its own depth from the light is not farther
// than what the light saw. Percentage-closer filtering averages that test over (2·r + 1)² texels
// (each tap of a sampler2DShadow already blends its 2×2 neighbours), so shadow edges are soft
// instead of stair-stepped.
#ifndef SINTESIS_SHADOW_SAMPLING
#define SINTESIS_SHADOW_SAMPLING

uniform sampler2DShadow shadow_map;
uniform mat4 shadow_matrix;   // eye space → [0, 1]³ of the light's depth texture
uniform int shadow_light;     // which light casts
uniform int shadow_pcf;       // r
uniform float shadow_bias;

// 1 where the light reaches the eye-space point P, 0 in shadow, fractions at the edges.
float shadow_visibility(vec3 P)
{
    vec4 q = shadow_matrix * vec4(P, 1.0);
    vec3 c = q.xyz / q.w;
    if (any(lessThan(c, vec3(0.0))) || any(greaterThan(c, vec3(1.0)))) return 1.0;  // outside the light's view
    vec2 texel = 1.0 / vec2(textureSize(shadow_map, 0));
    float lit = 0.0;
    for (int y = -shadow_pcf; y <= shadow_pcf; ++y)
        for (int x = -shadow_pcf; x <= shadow_pcf; ++x)
            lit += texture(shadow_map, vec3(c.xy + vec2(x, y) * texel, c.z - shadow_bias));
    float n = float(2 * shadow_pcf + 1);
    return lit / (n * n);
}

// What light i adds beyond its ambient term: the part a shadow takes away (eq 5.6 without eq 5.1).
vec3 direct_light(int i, vec3 N, vec3 V, vec3 P, vec3 kd)
{
    return phong_light(i, N, V, P, kd) - material.ka * lights[i].La.rgb;
}

#endif
