// Section 12.3: a particle system drawn by the graphics processor alone. The
// book describes this program but does not print it: every particle and its
// attributes sit in a buffer object, uploaded once, and at every run the
// vertex shader decides from the global time (tiempo) whether the particle is
// not yet born, alive or already dead. While it lives it moves with its
// velocity and gravity, and a noise texture read with the time (so as not to
// read always the same value) pushes it about; its colour and size change
// over its life. The CPU only changes uniforms from frame to frame.
//
// The attribute names are the ones sintesis feeds a particle program
// (in_start, in_velocity, in_birth, in_life, in_tint, in_random, in_corner);
// the uniforms are the ones it sets (tiempo, projection, camera, gravity,
// noise, noise_motion, ...). POINTS, BILLBOARD or QUAD is defined by the
// section's render key: a point sprite, or a square (in_corner) facing the
// camera or with the section's fixed orientation.

uniform mat4 projection, camera;  // camera: the view matrix, as in Listing 5.2
uniform float tiempo;             // global time (s)
uniform bool loop_life;           // loop = true: born again at the end of every life
uniform vec3 gravity;
uniform sampler3D noise;          // the noise texture: three channels in [0, 1]
uniform vec3 noise_motion;        // its strength, scale and speed
#if defined(POINTS)
uniform float viewport_height;    // pixels, to turn a size into a point size
#elif defined(QUAD)
uniform vec3 quad_right, quad_up;
#else
uniform vec3 camera_right, camera_up;  // the camera's axes in world space
#endif

in vec3 in_start;     // position at birth
in vec3 in_velocity;  // velocity at birth
in float in_birth;    // birth time (s)
in float in_life;     // lifetime (s)
in vec4 in_tint;      // the particle's own colour factor
in vec4 in_random;    // four random numbers in [0, 1), the particle's own
#ifndef POINTS
in vec2 in_corner;    // the square's corner in [-0.5, 0.5]²
#endif

out vec4 colorParticula;
#ifndef POINTS
out vec2 coordTextura;  // the corner in [0, 1]²
#endif

// life_color(f) and life_size(f): the section's color and size lists over the life fraction f.
#include "particles/common.glsl"

void main()
{
    float edad = tiempo - in_birth;                         // negative: not yet born
    if (loop_life && edad >= 0.0) edad = mod(edad, in_life);
    if (edad < 0.0 || edad >= in_life) {
        // Not born yet, or dead: moved outside the view volume, so it is clipped away.
        colorParticula = vec4(0.0);
#ifndef POINTS
        coordTextura = vec2(0.0);
#endif
        gl_PointSize = 1.0;
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
        return;
    }

    // Alive: its behaviour.
    float vida = edad / in_life;                            // 0 at birth, 1 at death
    vec3 posicion = in_start + in_velocity * edad + 0.5 * gravity * edad * edad;
    if (noise_motion.x != 0.0) {
        vec3 c = in_random.xyz + in_start * noise_motion.y + vec3(0.0, 0.0, noise_motion.z * tiempo);
        posicion += noise_motion.x * (2.0 * texture(noise, c).rgb - 1.0) * min(edad, 1.0);
    }
    colorParticula = life_color(vida) * in_tint;
    float tamano = life_size(vida);

#if defined(POINTS)
    gl_Position = projection * camera * vec4(posicion, 1.0);
    // A world-space size in pixels: how high a segment of that length looks at this depth.
    gl_PointSize = max(1.0, tamano * projection[1][1] * 0.5 * viewport_height / gl_Position.w);
#else
#if defined(QUAD)
    vec3 derecha = quad_right, arriba = quad_up;
#else
    vec3 derecha = camera_right, arriba = camera_up;
#endif
    posicion += (in_corner.x * derecha + in_corner.y * arriba) * tamano;
    coordTextura = in_corner + 0.5;
    gl_Position = projection * camera * vec4(posicion, 1.0);
#endif
}
