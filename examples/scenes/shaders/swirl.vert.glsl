// A reader's particle shader (section 12.3), for particles_custom.toml: sintesis
// feeds every particle's attributes from a buffer object filled once; this
// shader decides from the time whether the particle is unborn, alive or dead,
// and, while it lives, lifts it along its velocity while turning it about the
// y axis, coloured by its own random number.

in vec3 in_start;     // position at birth (on the emitter's disc)
in vec3 in_velocity;  // velocity at birth
in float in_birth;    // birth time (s)
in float in_life;     // lifetime (s)
in vec4 in_random;    // four random numbers in [0, 1), the particle's own
in vec2 in_corner;    // the billboard's corner in [-0.5, 0.5]²

uniform mat4 projection, view;
uniform vec3 camera_right, camera_up;  // the camera's axes in world space
uniform float tiempo;                  // the scene time (s)
uniform bool loop_life;                // the section's loop: born again at the end of every life
uniform float giro;                    // radians per second about y (the scene's uniforms.giro)
uniform float pulso;                   // brightness (the scene's uniforms.pulso)

out vec4 color;
out vec2 uv;

void main()
{
    float edad = tiempo - in_birth;       // negative: not born yet
    if (loop_life && edad >= 0.0) edad = mod(edad, in_life);
    if (edad < 0.0 || edad >= in_life) {  // unborn or dead: outside the view volume, clipped
        color = vec4(0.0);
        uv = vec2(0.0);
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
        return;
    }
    float f = edad / in_life;             // 0 at birth, 1 at death
    vec3 p = in_start + in_velocity * edad;
    float a = giro * edad;
    p.xz = mat2(cos(a), -sin(a), sin(a), cos(a)) * p.xz;
    vec3 tono = 0.5 + 0.5 * cos(6.28318 * (in_random.x + vec3(0.0, 0.33, 0.67)));
    color = vec4(tono * pulso, 0.4 * (1.0 - f));
    float size = 0.1 * (1.0 - 0.6 * f);
    vec3 w = p + (in_corner.x * camera_right + in_corner.y * camera_up) * size;
    uv = in_corner + 0.5;
    gl_Position = projection * view * vec4(w, 1.0);
}
