// Weighted blended OIT (McGuire and Bavoil, 2013), composite: the weighted average colour of the
// transparent surfaces over a pixel, Σ w·α·C / Σ w·α, covers the opaque image with opacity
// 1 − Π (1 − α). Drawn with blend (SRC_ALPHA, ONE_MINUS_SRC_ALPHA):
//     C = (1 − Π(1 − α)) · average + Π(1 − α) · C_opaque
// For one surface this is exactly eq 7.1.
uniform sampler2D accumulation;  // Σ w·(α·C, α)
uniform sampler2D revealage;     // Π (1 − α)

out vec4 frag_color;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float revealed = texelFetch(revealage, p, 0).r;
    if (revealed >= 1.0) discard;  // no transparent surface here: the opaque colour stays untouched
    vec4 acc = texelFetch(accumulation, p, 0);
    frag_color = vec4(acc.rgb / max(acc.a, 1e-6), 1.0 - revealed);
}
