// GPU particle system (section 12.3): every particle's attributes sit in a
// buffer object uploaded once; this shader decides whether the particle is
// unborn, alive or dead from the global time and, while it lives, where it is
// and how it looks. The CPU only changes uniforms from frame to frame.
//
// Variants: POINTS (one point sprite per particle), BILLBOARD (a camera-facing
// square, instanced), QUAD (a square with a fixed orientation, instanced;
// with WAVE it flutters like a flag, figure 12.2). SIMULATED reads the
// position integrated by simulate.vert.glsl instead of the analytic motion.
#include "particles/common.glsl"

in vec3 in_start;         // position at birth
in vec3 in_velocity;      // velocity at birth
in float in_birth;        // birth time (s)
in float in_life;         // lifetime (s)
in vec4 in_tint;          // per-particle colour factor
in vec4 in_random;        // four uniform random numbers in [0, 1)
#ifdef SIMULATED
in vec3 in_sim_position;  // simulated position at this time
#endif
#ifndef POINTS
in vec2 in_corner;        // the square's corner in [-0.5, 0.5]², per vertex
#endif

uniform mat4 view;
uniform mat4 projection;
uniform float time;          // global time (s)
uniform vec3 gravity;
uniform bool loop_life;
uniform sampler3D noise;     // three noise channels: a displacement field
uniform vec3 noise_motion;   // strength, scale, speed
#ifdef POINTS
uniform float viewport_height;
#endif
#ifdef QUAD
uniform vec3 quad_right;
uniform vec3 quad_up;
uniform vec3 quad_normal;
#endif
#ifdef WAVE
uniform vec3 wave;           // amplitude (in sizes), frequency (noise cells along the flag), speed
#endif

// What the fragment stage reads (particles.frag.glsl): a reader's vertex shader drawn with it
// writes the same, v_uv only for squares and v_shade only for waving flags.
out vec4 v_color;
#ifndef POINTS
out vec2 v_uv;               // the square's corner in [0, 1]²
#endif
#ifdef WAVE
out float v_shade;           // brightness of the ripples
#endif

#ifdef WAVE
// Displacement of the flag at "along" (0 at the pole, 1 at the free end): noise read at a
// coordinate that slides with time, so the ripple travels from the pole outwards.
float flag_wave(float along) {
    vec3 c = vec3(along * wave.y - wave.z * time, in_random.y, in_random.z);
    return (2.0 * texture(noise, c).r - 1.0) * along;
}
#endif

void main() {
    float age = particle_age(time, in_birth, in_life, loop_life);
#ifndef POINTS
    v_uv = vec2(0.5);
#endif
#ifdef WAVE
    v_shade = 1.0;
#endif
    if (!particle_alive(age, in_life)) {
        // Unborn or dead: outside the clip volume, so the primitive is clipped away.
        v_color = vec4(0.0);
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
        gl_PointSize = 1.0;
        return;
    }
    float f = age / in_life;  // life fraction
#ifdef SIMULATED
    vec3 p = in_sim_position;
#else
    vec3 p = in_start + in_velocity * age + 0.5 * gravity * age * age;
    if (noise_motion.x != 0.0) {
        // The noise texture, read with the time so as not to read always the same value.
        vec3 c = in_random.xyz + in_start * noise_motion.y + vec3(0.0, 0.0, noise_motion.z * time);
        p += noise_motion.x * (2.0 * texture(noise, c).rgb - 1.0) * min(age, 1.0);
    }
#endif
    float size = life_size(f);
    v_color = life_color(f) * in_tint;
#if defined(POINTS)
    gl_Position = projection * view * vec4(p, 1.0);
    // World-space size to pixels: the projected height of a segment of length `size` at this depth.
    gl_PointSize = max(1.0, size * projection[1][1] * 0.5 * viewport_height / gl_Position.w);
#elif defined(QUAD)
    vec3 w = p + (in_corner.x * quad_right + in_corner.y * quad_up) * size;
    v_uv = in_corner + 0.5;
#ifdef WAVE
    float along = in_corner.x + 0.5;
    float d = flag_wave(along);
    w += quad_normal * (wave.x * size * d);
    float slope = (flag_wave(min(along + 0.05, 1.0)) - flag_wave(max(along - 0.05, 0.0))) / 0.1;
    v_shade = clamp(1.0 + 0.6 * wave.x * slope, 0.45, 1.35);  // cheap shading of the ripples
#endif
    gl_Position = projection * view * vec4(w, 1.0);
#else
    vec4 P = view * vec4(p, 1.0);
    P.xy += in_corner * size;  // a square facing the camera
    gl_Position = projection * P;
    v_uv = in_corner + 0.5;
#endif
}
