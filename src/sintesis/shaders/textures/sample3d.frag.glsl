// texture(sampler3D, p) at a per-pixel point p read from a float texture (exact inputs for tests).
uniform sampler2D points;    // RGB32F, one (s, t, r) per pixel
uniform sampler3D volume;

out vec4 frag_color;

void main()
{
    vec3 p = texelFetch(points, ivec2(gl_FragCoord.xy), 0).xyz;
    frag_color = texture(volume, p);
}
