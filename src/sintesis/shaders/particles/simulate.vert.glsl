// Particle simulation step (beyond the book): one fixed time step of forces
// and ground collisions, written back with transform feedback. Births, deaths
// and rebirths still follow the global time, as in particles.vert.glsl.
#include "particles/common.glsl"

in vec3 in_start;
in vec3 in_velocity;
in float in_birth;
in float in_life;
in vec4 in_random;
in vec3 in_sim_position;  // state at time t
in vec3 in_sim_velocity;

uniform float time;        // t, the start of the step
uniform float dt;          // the step
uniform vec3 gravity;
uniform float drag;        // linear drag: a = −drag·v
uniform bool loop_life;
uniform sampler3D noise;
uniform vec3 noise_motion; // strength (an acceleration here), scale, speed
uniform bool has_ground;
uniform float ground;      // y of the ground plane
uniform float restitution; // share of the normal speed kept at a bounce
uniform float friction;    // share of the tangential speed lost at a bounce

out vec3 out_pos;
out vec3 out_vel;

void main() {
    float a0 = particle_age(time, in_birth, in_life, loop_life);
    float a1 = particle_age(time + dt, in_birth, in_life, loop_life);
    vec3 p = in_sim_position;
    vec3 v = in_sim_velocity;
    float h = dt;
    if (a1 < 0.0) {                      // not yet born: wait at the emitter
        p = in_start;
        v = in_velocity;
        h = 0.0;
    } else if (a0 < 0.0 || a1 < a0) {    // born (or born again) during this step
        p = in_start;
        v = in_velocity;
        h = a1;
    }
    if (h > 0.0) {
        vec3 acc = gravity - drag * v;
        if (noise_motion.x != 0.0) {
            vec3 c = in_random.xyz + p * noise_motion.y + vec3(0.0, 0.0, noise_motion.z * time);
            acc += noise_motion.x * (2.0 * texture(noise, c).rgb - 1.0);
        }
        v += acc * h;                    // semi-implicit Euler: velocity first
        p += v * h;
        if (has_ground && p.y < ground) {
            p.y = ground + (ground - p.y) * restitution;
            if (v.y < 0.0) v.y = -v.y * restitution;
            v.xz *= 1.0 - friction;
        }
    }
    out_pos = p;
    out_vel = v;
}
