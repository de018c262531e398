// Listing 5.1: the Phong lighting model for one light, without the attenuation
// factor (eq 5.6 with a = 1, b = c = 0). Included by Listings 5.2 and 5.3 after
// they declare the uniforms it reads, so it declares none itself.
// The light's ambient, diffuse and specular intensities and the material's
// reflectances are vec4s: their w (1) only reaches the alpha of the result.

// Ka, Kd, Ks, alfa, La, Ld y Ls son variables uniformes
// N, L y V se asumen normalizados
vec4 phong(vec3 N, vec3 L, vec3 V)
{
    float NdotL = dot(N, L);
    vec4 color = Ka * La;
    if (NdotL > 0.0)
    {
        vec3 R = normalize(2 * N * NdotL - L);   // eq 5.5: R = 2N(N·L) − L
        float RdotV_n = pow(max(0.0, dot(R, V)), alfa);

        color = color + ((NdotL * (Ld * Kd)) + (RdotV_n * (Ls * Ks)));
    }
    return color;
}
