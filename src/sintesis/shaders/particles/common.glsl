// Particle life (section 12.3): what the vertex shader decides from the global time alone.
#ifndef PARTICLES_COMMON
#define PARTICLES_COMMON

#define MAX_STOPS 8

uniform vec4 color_stops[MAX_STOPS];  // colour (RGBA) over life, evenly spaced from birth to death
uniform int color_count;
uniform float size_stops[MAX_STOPS];  // size over life, evenly spaced
uniform int size_count;

// Age of a particle at time t: negative while unborn; with loop_life it is
// born again at every multiple of its lifetime after the first birth.
float particle_age(float t, float birth, float life, bool loop_life) {
    float age = t - birth;
    if (loop_life && age >= 0.0) age = mod(age, life);
    return age;
}

bool particle_alive(float age, float life) {
    return age >= 0.0 && age < life;
}

vec4 life_color(float f) {
    if (color_count <= 1) return color_stops[0];
    float x = clamp(f, 0.0, 1.0) * float(color_count - 1);
    int i = min(int(floor(x)), color_count - 2);
    return mix(color_stops[i], color_stops[i + 1], x - float(i));
}

float life_size(float f) {
    if (size_count <= 1) return size_stops[0];
    float x = clamp(f, 0.0, 1.0) * float(size_count - 1);
    int i = min(int(floor(x)), size_count - 2);
    return mix(size_stops[i], size_stops[i + 1], x - float(i));
}
#endif
