#version 330 core
// The floor's fragment shader: Phong (eqs 5.1–5.6) for one point light, eye space, no attenuation.
in vec3 v_normal;
in vec3 v_position;

uniform vec3 light_eye;
uniform vec3 La;
uniform vec3 Ld;
uniform vec3 Ls;
uniform vec3 ka;
uniform vec3 kd;
uniform vec3 ks;
uniform float shininess;

out vec4 frag_color;

void main() {
    vec3 N = normalize(v_normal);
    vec3 L = normalize(light_eye - v_position);
    vec3 V = normalize(-v_position);
    float NdotL = dot(N, L);
    vec3 c = ka * La + kd * Ld * max(NdotL, 0.0);
    if (NdotL > 0.0) c += ks * Ls * pow(max(dot(reflect(-L, N), V), 0.0), shininess);
    frag_color = vec4(c, 1.0);
}
