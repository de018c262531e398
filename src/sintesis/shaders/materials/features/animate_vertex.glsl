// Shader animation (section 12.1), vertex side: a time uniform the application updates moves the
// vertex along its normal by a noise texture read at coordinates that slide with time (Listing 12.1).
// Part of the object's own program (passes/animate.py), like the features of chapter 8.
#ifndef SINTESIS_ANIMATE_VERTEX
#define SINTESIS_ANIMATE_VERTEX

uniform float time;                // the book's "tiempo", in seconds

#ifdef ANIMATE_DISPLACE
uniform sampler2D animate_noise2d; // the book's "ruido"
uniform float animate_s1;          // S1: how many noise tiles per unit of texture coordinate
uniform float animate_s2;          // S2: displacement scale
uniform vec2 animate_velocity;     // the book adds tiempo to both coordinates: (1, 1)
uniform bool animate_signed;       // use 2·noise − 1 (centred) instead of noise in [0, 1]
out vec3 v_base;                   // undisplaced eye-space position and the noise coordinates,
out vec2 v_noise_uv;               // for the shading normal (animate_fragment.glsl)

// Listing 12.1: valor = texture(ruido, coordTextura * S1 + tiempo) * S2; nuevaPosicion = posicion + valor,
// here as a distance along the normal.
vec3 animate_displace(vec3 p, vec3 n, vec2 uv)
{
    float h = texture(animate_noise2d, uv * animate_s1 + animate_velocity * time).r;
    if (animate_signed) h = 2.0 * h - 1.0;
    return p + normalize(n) * (h * animate_s2);
}
#endif

#ifdef ANIMATE_NOISE3D
out vec3 v_anim_object;            // undisplaced object coordinates, for the moving 3D texture
#endif

#endif
