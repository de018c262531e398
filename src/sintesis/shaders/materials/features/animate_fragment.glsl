// Shader animation (section 12.1), fragment side: texture wobble (texture coordinates moved by
// sines of time), a moving 3D texture (its coordinates translated with time), and the normal of
// the surface Listing 12.1 displaces. The fade (alpha) is the material's, set per frame.
#ifndef SINTESIS_ANIMATE_FRAGMENT
#define SINTESIS_ANIMATE_FRAGMENT

uniform float time;

#ifdef ANIMATE_WOBBLE
uniform vec3 animate_wobble;       // amplitude, frequency (waves per unit of uv), speed (radians per second)

vec2 animate_wobble_uv(vec2 uv)
{
    const float TAU = 6.28318530718;
    return uv + animate_wobble.x * vec2(sin(TAU * animate_wobble.y * uv.y + animate_wobble.z * time),
                                        sin(TAU * animate_wobble.y * uv.x + animate_wobble.z * time));
}
#endif

#ifdef ANIMATE_NOISE3D
uniform sampler3D animate_noise3d;
uniform float animate_noise3d_s1;      // S1: texture repeats per unit of object space
uniform float animate_noise3d_s2;      // S2: scale of the value
uniform vec3 animate_noise3d_velocity; // how fast the texture slides through the object
uniform vec3 animate_noise3d_color_a;
uniform vec3 animate_noise3d_color_b;
in vec3 v_anim_object;

vec3 animate_noise3d_color()
{
    float n = texture(animate_noise3d, v_anim_object * animate_noise3d_s1 + animate_noise3d_velocity * time).r
              * animate_noise3d_s2;
    return mix(animate_noise3d_color_a, animate_noise3d_color_b, clamp(n, 0.0, 1.0));
}
#endif

#ifdef ANIMATE_DISPLACE
uniform sampler2D animate_noise2d;
uniform float animate_s1;
uniform float animate_s2;
uniform vec2 animate_velocity;
uniform bool animate_signed;
in vec3 v_base;
in vec2 v_noise_uv;

float animate_height(vec2 uv)
{
    float n = texture(animate_noise2d, uv * animate_s1 + animate_velocity * time).r;
    return (animate_signed ? 2.0 * n - 1.0 : n) * animate_s2;
}

// Normal of the displaced surface P0 + N0·h(u, v): the tangents dP0/du, dP0/dv come from how the
// undisplaced position and the texture coordinates change across the pixel (a cotangent frame),
// the slopes of h from the noise texture itself, so the shading is smooth between vertices.
vec3 animate_displaced_normal(vec3 N0)
{
    vec3 dp1 = dFdx(v_base), dp2 = dFdy(v_base);
    vec2 duv1 = dFdx(v_noise_uv), duv2 = dFdy(v_noise_uv);
    float det = duv1.x * duv2.y - duv1.y * duv2.x;
    if (abs(det) < 1e-12) return N0;
    vec3 T = (dp1 * duv2.y - dp2 * duv1.y) / det;
    vec3 B = (dp2 * duv1.x - dp1 * duv2.x) / det;
    float e = 1.0 / 256.0;
    float hu = (animate_height(v_noise_uv + vec2(e, 0.0)) - animate_height(v_noise_uv - vec2(e, 0.0))) / (2.0 * e);
    float hv = (animate_height(v_noise_uv + vec2(0.0, e)) - animate_height(v_noise_uv - vec2(0.0, e))) / (2.0 * e);
    vec3 N = normalize(cross(T + N0 * hu, B + N0 * hv));
    return dot(N, N0) < 0.0 ? -N : N;
}
#endif

#endif
