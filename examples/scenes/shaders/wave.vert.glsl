// A reader's vertex shader: the sphere's vertices move along their normal by a wave that travels
// around the sphere in time. sintesis fills model, view, projection, normal_matrix and time because
// they are declared with those names; amplitude is this program's own uniform (the scene gives it).
in vec3 in_position;
in vec3 in_normal;
in vec2 in_texcoord;

uniform mat4 model, view, projection;
uniform mat3 normal_matrix;
uniform float time;
uniform float amplitude;

out vec3 eye_position;
out vec3 eye_normal;
out vec2 uv;

void main()
{
    float wave = amplitude * sin(8.0 * in_position.y + 3.0 * time);
    vec4 p = view * model * vec4(in_position + wave * in_normal, 1.0);
    eye_position = p.xyz;
    eye_normal = normal_matrix * in_normal;
    uv = in_texcoord;
    gl_Position = projection * p;
}
