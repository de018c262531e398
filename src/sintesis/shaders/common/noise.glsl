// Noise read from a 3D texture (section 8.3, Listing 8.4): the book's third and fastest way,
// "store the noise function's result and give it to the GPU as a texture".
// The volume is sintesis.textures.noise_texture3d(): tileable fBm in [0, 1], uploaded with the
// book's GL_REPEAT wrap and GL_LINEAR filter, so any scale of the coordinates is seamless.
#ifndef SINTESIS_COMMON_NOISE
#define SINTESIS_COMMON_NOISE

uniform sampler3D noise3d;

// Noise in [0, 1] at q (texture coordinates: one volume per unit).
float noise3(vec3 q)
{
    return texture(noise3d, q).r;
}

// Signed noise in [-1, 1].
float snoise3(vec3 q)
{
    return 2.0 * texture(noise3d, q).r - 1.0;
}

// Perlin's turbulence: sum of |noise| over octaves, each twice the frequency and half the
// amplitude of the last, normalised to [0, 1].
float turbulence3(vec3 q, int octaves)
{
    float sum = 0.0;
    float amplitude = 1.0;
    float norm = 0.0;
    for (int i = 0; i < octaves; ++i) {
        sum += amplitude * abs(snoise3(q));
        norm += amplitude;
        q *= 2.0;
        amplitude *= 0.5;
    }
    return sum / norm;
}

#endif
