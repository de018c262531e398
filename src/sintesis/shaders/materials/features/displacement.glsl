// Displacement mapping (section 8.5, Figure 8.7): the vertex shader reads a displacement map and
// moves each vertex along its normal, P' = P + N · h(s, t) · amount. The mesh must be finely
// tessellated: only vertices move. The moved surface is lit with the normal of its own triangles
// (materials/features/displaced_normal.glsl, in the fragment shader).
#ifndef SINTESIS_DISPLACEMENT
#define SINTESIS_DISPLACEMENT

uniform sampler2D displacement_map;
uniform float displacement_amount;
uniform vec2 displacement_repeat;

vec3 displace(vec3 p, vec3 n, vec2 st)
{
    float h = textureLod(displacement_map, st * displacement_repeat, 0.0).r;   // no derivatives here: level 0
    return p + normalize(n) * h * displacement_amount;
}

#endif
