// The Phong lighting model (eqs 5.1–5.7, Listing 5.1), written once and
// included by the Gouraud (Listing 5.2) and Phong (Listing 5.3) programs.
#include "lights.glsl"

struct Material {
    vec3 ka;
    vec3 kd;
    vec3 ks;
    float shininess;  // α of eq 5.4 (Table 5.1's value × 128, see Errata)
};

#ifdef INSTANCE_MATERIAL
Material material;  // this instance's, set at the top of main (common/instancing.glsl)
#else
uniform Material material;
#endif
// Parallel projection: the viewer is at infinity along +Z (eye space). ORTHOGRAPHIC (0 or 1)
// fixes it when the program is built (render/renderer.py); without it, it is a uniform.
#ifdef ORTHOGRAPHIC
const bool orthographic = ORTHOGRAPHIC != 0;
#else
uniform bool orthographic;
#endif

// V: unit vector from the surface point (eye space) towards the viewer.
vec3 view_vector(vec3 P) {
    return orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-P);
}

// One light: ambient + attenuation·spot·(diffuse + specular).
// N: unit normal, V: unit vector to the viewer, P: eye-space position.
#if defined(LIGHT_COUNT) && defined(LIGHT_TYPES) && LIGHT_COUNT > 0
// The lights' types known when the program is built: the branches below fold away.
const int light_types[LIGHT_COUNT] = int[LIGHT_COUNT](LIGHT_TYPES);
#define LIGHT_TYPE(i, l) light_types[i]
#ifdef LIGHT_ATTENUATED
// false for a light whose attenuation is (1, 0, 0): eq 5.3 is 1 there and is not evaluated.
const bool light_attenuated[LIGHT_COUNT] = bool[LIGHT_COUNT](LIGHT_ATTENUATED);
#define ATTENUATED(i) light_attenuated[i]
#endif
#else
#define LIGHT_TYPE(i, l) int(l.params.x)
#endif
#ifndef ATTENUATED
#define ATTENUATED(i) true
#endif

vec3 phong_light(int i, vec3 N, vec3 V, vec3 P, vec3 kd) {
    Light l = lights[i];
    int type = LIGHT_TYPE(i, l);
    vec3 L;
    float factor = 1.0;
    if (type == LIGHT_DIRECTIONAL) {
        L = normalize(-l.direction.xyz);  // L points from the surface to the light
    } else {
        vec3 toLight = l.position.xyz - P;
        float d = length(toLight);
        L = toLight / d;
        if (ATTENUATED(i)) factor = 1.0 / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);  // eq 5.3
        if (type == LIGHT_SPOT) {
            // Figure 5.5: lit only inside the cone; the angle is between −L and S (Errata).
            float cosAngle = dot(-L, normalize(l.direction.xyz));
            factor *= cosAngle < l.params.y ? 0.0 : pow(max(cosAngle, 0.0), l.params.z);
        }
    }
    vec3 ambient = material.ka * l.La.rgb;                               // eq 5.1
    float NdotL = dot(N, L);
    vec3 diffuse = kd * l.Ld.rgb * max(NdotL, 0.0);                      // eq 5.2
    vec3 specular = vec3(0.0);
    if (NdotL > 0.0) {
        vec3 R = reflect(-L, N);                                         // eq 5.5: R = 2N(N·L) − L
        specular = material.ks * l.Ls.rgb * pow(max(dot(R, V), 0.0), material.shininess);  // eq 5.4
    }
    return ambient + factor * (diffuse + specular);                      // eq 5.6
}

// All lights summed (eq 5.7). kd may be modulated by a texture (figure 6.1).
vec3 phong(vec3 N, vec3 V, vec3 P, vec3 kd) {
    vec3 color = vec3(0.0);
#ifdef LIGHT_COUNT
    for (int i = 0; i < LIGHT_COUNT; ++i) {  // known when the program is built: the loop unrolls
#else
    for (int i = 0; i < light_count.x && i < MAX_LIGHTS; ++i) {
#endif
        color += phong_light(i, N, V, P, kd);
    }
    return color;
}
