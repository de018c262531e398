// A reader's fragment shader: the image on `pattern`, tinted, lit by sintesis's own Phong
// function (common/phong.glsl, Listing 5.1) with all the scene's lights; ka, ks and the
// shininess are the object's material (sintesis fills the struct `material` it declares).
#include "common/phong.glsl"

in vec3 eye_position;
in vec3 eye_normal;
in vec2 uv;

uniform vec3 tint;
uniform sampler2D pattern;

out vec4 colorFragmento;

void main()
{
    vec3 N = normalize(eye_normal);
    vec3 V = normalize(-eye_position);
    vec3 base = texture(pattern, uv).rgb * tint;
    colorFragmento = vec4(phong(N, V, eye_position, base), 1.0);
}
