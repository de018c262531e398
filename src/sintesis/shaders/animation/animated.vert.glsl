// Shader animation (section 12.1): a time uniform the application updates
// changes the object. With DISPLACE the vertex moves along its normal by a
// noise texture read at coordinates that slide with time (Listing 12.1).
#include "common/texturing.glsl"

in vec3 in_position;
in vec3 in_normal;
in vec4 in_color;
in vec2 in_texcoord;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normal_matrix;  // of view·model (Listing 3.1)
uniform float time;          // the book's "tiempo", in seconds

#ifdef DISPLACE
uniform sampler2D noise2d;   // the book's "ruido"
uniform float S1;            // how many noise tiles per unit of texture coordinate
uniform float S2;            // displacement scale
uniform vec2 noise_velocity; // the book adds tiempo to both coordinates: (1, 1)
uniform bool noise_signed;   // use 2·noise − 1 (centred) instead of noise in [0, 1]
#endif

out vec3 v_normal;
out vec3 v_position;
out vec3 v_color;
out vec2 v_texcoord;
out vec3 v_object;  // undisplaced object coordinates, for the 3D texture
#ifdef DISPLACE
out vec3 v_base;    // undisplaced eye-space position and the noise coordinates, for the shading normal
out vec2 v_noise_uv;
#endif

void main() {
    vec3 p = in_position;
#ifdef DISPLACE
    // Listing 12.1: valor = texture(ruido, coordTextura * S1 + tiempo) * S2; nuevaPosicion = posicion + valor,
    // here as a distance along the normal.
    float n = texture(noise2d, in_texcoord * S1 + noise_velocity * time).r;
    if (noise_signed) n = 2.0 * n - 1.0;
    p += normalize(in_normal) * (n * S2);
    v_base = (view * model * vec4(in_position, 1.0)).xyz;
    v_noise_uv = in_texcoord;
#endif
    vec4 P = view * model * vec4(p, 1.0);
    v_position = P.xyz;
    v_normal = normal_matrix * in_normal;
    v_color = in_color.rgb;
    v_object = in_position;
    v_texcoord = texcoord_transform(in_texcoord, in_position);
    gl_Position = projection * P;
}
