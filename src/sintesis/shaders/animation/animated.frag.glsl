// Shader animation (section 12.1), fragment side: texture wobble (texture
// coordinates moved by sines of time), a moving 3D texture (its coordinates
// translated with time) and the fade (alpha, set per frame from an expression).
#ifdef LIT
#include "common/phong.glsl"
#endif
#include "common/output.glsl"
#include "common/texturing.glsl"

in vec3 v_normal;
in vec3 v_position;
in vec3 v_color;
in vec2 v_texcoord;
in vec3 v_object;

uniform float time;
uniform float alpha;
uniform vec4 color;            // unlit colour
uniform bool use_vertex_color;
uniform bool double_sided;

#ifdef WOBBLE
uniform vec3 wobble;           // amplitude, frequency (waves per unit of uv), speed (radians per second)
#endif
#ifdef DISPLACE
uniform sampler2D noise2d;
uniform float S1;
uniform float S2;
uniform vec2 noise_velocity;
uniform bool noise_signed;
in vec3 v_base;
in vec2 v_noise_uv;

float displacement(vec2 uv) {
    float n = texture(noise2d, uv * S1 + noise_velocity * time).r;
    return (noise_signed ? 2.0 * n - 1.0 : n) * S2;
}

// Normal of the displaced surface P0 + N0·h(u, v): the tangents dP0/du, dP0/dv come from how the
// undisplaced position and the texture coordinates change across the pixel (a cotangent frame),
// the slopes of h from the noise texture itself, so the shading is smooth between vertices.
vec3 displaced_normal(vec3 N0) {
    vec3 dp1 = dFdx(v_base), dp2 = dFdy(v_base);
    vec2 duv1 = dFdx(v_noise_uv), duv2 = dFdy(v_noise_uv);
    float det = duv1.x * duv2.y - duv1.y * duv2.x;
    if (abs(det) < 1e-12) return N0;
    vec3 T = (dp1 * duv2.y - dp2 * duv1.y) / det;
    vec3 B = (dp2 * duv1.x - dp1 * duv2.x) / det;
    float e = 1.0 / 256.0;
    float hu = (displacement(v_noise_uv + vec2(e, 0.0)) - displacement(v_noise_uv - vec2(e, 0.0))) / (2.0 * e);
    float hv = (displacement(v_noise_uv + vec2(0.0, e)) - displacement(v_noise_uv - vec2(0.0, e))) / (2.0 * e);
    vec3 N = normalize(cross(T + N0 * hu, B + N0 * hv));
    return dot(N, N0) < 0.0 ? -N : N;
}
#endif
#ifdef NOISE3D
uniform sampler3D noise3d;
uniform float noise3d_s1;      // S1: texture repeats per unit of object space
uniform float noise3d_s2;      // S2: scale of the value
uniform vec3 noise3d_velocity; // how fast the texture slides through the object
uniform vec3 noise3d_color_a;
uniform vec3 noise3d_color_b;
#endif

out vec4 frag_color;

void main() {
    vec2 uv = v_texcoord;
#ifdef WOBBLE
    const float TAU = 6.28318530718;
    uv += wobble.x * vec2(sin(TAU * wobble.y * uv.y + wobble.z * time),
                          sin(TAU * wobble.y * uv.x + wobble.z * time));
#endif
#ifdef LIT
    vec3 base = use_vertex_color ? v_color : material.kd;
#else
    vec3 base = use_vertex_color ? v_color : color.rgb;
#endif
#ifdef NOISE3D
    float n = texture(noise3d, v_object * noise3d_s1 + noise3d_velocity * time).r * noise3d_s2;
    base *= mix(noise3d_color_a, noise3d_color_b, clamp(n, 0.0, 1.0));
#endif
    base *= texture_color(uv);
#ifdef LIT
    vec3 N = normalize(v_normal);
    if (double_sided && !gl_FrontFacing) N = -N;
#ifdef DISPLACE
    N = displaced_normal(N);
#endif
    vec3 rgb = phong(N, normalize(-v_position), v_position, base);
#else
    vec3 rgb = base;
#endif
    frag_color = encode_output(vec4(rgb, alpha));
}
