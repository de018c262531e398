// A reader's particle shader, fragment stage (particles_custom.toml): a round
// spot with a soft rim.

in vec4 color;
in vec2 uv;
out vec4 colorFragmento;

void main()
{
    float r = length(uv - 0.5) * 2.0;  // 0 at the centre, 1 at the rim
    if (r > 1.0) discard;
    colorFragmento = vec4(color.rgb, color.a * smoothstep(1.0, 0.5, r));
}
