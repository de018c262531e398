// Lights in a uniform buffer (std140), all in eye coordinates (Errata:
// Listings 5.2/5.3 subtract eye-space positions, so the light must be there too).
#ifndef MAX_LIGHTS
#define MAX_LIGHTS 16
#endif

#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

struct Light {
    vec4 position;     // xyz: eye-space position (point, spot)
    vec4 direction;    // xyz: eye-space direction the rays travel (directional, spot axis S)
    vec4 La;           // ambient intensity
    vec4 Ld;           // diffuse intensity
    vec4 Ls;           // specular intensity
    vec4 attenuation;  // a, b, c of 1/(a + b·d + c·d²)
    vec4 params;       // x: type, y: cos(cut-off), z: spot exponent
};

layout(std140) uniform Lights {
    Light lights[MAX_LIGHTS];
    ivec4 light_count;  // x: how many of lights[] are in use
};
