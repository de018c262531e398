// Listing 8.1's lookup, texture(samplerCube, r), for a per-pixel direction r read from a float texture.
uniform sampler2D directions;   // RGB32F, one direction per pixel
uniform samplerCube cube;

out vec4 frag_color;

void main()
{
    vec3 r = texelFetch(directions, ivec2(gl_FragCoord.xy), 0).xyz;
    frag_color = vec4(texture(cube, r).rgb, 1.0);
}
