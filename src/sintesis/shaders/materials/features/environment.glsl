// Environment mapping with a cube map (section 8.1, Listing 8.1): the view vector reflected about
// the normal, R = reflect(I, N), looks up samplerCube, which picks the face by the major axis of R
// (the OpenGL rule, see the Errata about eq 8.1). The reflection is computed in eye space, as in the
// listing, and turned to world space by environment_rotation (the inverse of the view's rotation),
// so the map stays fixed to the world while the camera moves; with the identity the map turns
// with the camera, as Listing 8.1 does literally.
#ifndef SINTESIS_ENVIRONMENT
#define SINTESIS_ENVIRONMENT

uniform samplerCube environment_map;
uniform mat3 environment_rotation;
uniform float environment_amount;  // 1: a perfect mirror; less mixes in the lit colour

// N: unit eye-space normal, P: eye-space position.
vec3 environment_color(vec3 N, vec3 P)
{
    vec3 I = orthographic ? vec3(0.0, 0.0, -1.0) : normalize(P);   // from the eye to the point
    vec3 R = reflect(I, N);
    return texture(environment_map, environment_rotation * R).rgb;
}

#endif
