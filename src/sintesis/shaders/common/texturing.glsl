// 2D textures (chapter 6): up to TEXTURE_COUNT units multiplied in (modulate,
// figure 6.1), texture coordinates from the mesh or generated from the object's position.
#ifndef COMMON_TEXTURING
#define COMMON_TEXTURING

#ifdef TEXTURE_COUNT
uniform sampler2D textures[TEXTURE_COUNT];
uniform vec2 texture_scale[TEXTURE_COUNT];
#endif
uniform int texcoord_mode;  // 0 mesh, 1 planar (xy), 2 spherical, 3 cylindrical

// TEXCOORD 0 (a material with no texture and no technique that reads them): the programs pass
// no texture coordinate from the vertex to the fragment stage.
#if defined(TEXCOORD) && TEXCOORD == 0
#define HAS_TEXCOORD 0
#else
#define HAS_TEXCOORD 1
#endif

vec2 texcoord_transform(vec2 uv, vec3 p) {
    if (texcoord_mode == 1) return p.xy * 0.5 + 0.5;
    if (texcoord_mode == 2) {
        vec3 d = normalize(p);
        return vec2(atan(d.x, d.z) / 6.28318530718 + 0.5, asin(clamp(d.y, -1.0, 1.0)) / 3.14159265359 + 0.5);
    }
    if (texcoord_mode == 3) return vec2(atan(p.x, p.z) / 6.28318530718 + 0.5, p.y);
    return uv;
}

// GLSL 3.30 indexes sampler arrays with constants only, so the units are spelled out (up to 4).
vec3 texture_color(vec2 uv) {
    vec3 c = vec3(1.0);
#if defined(TEXTURE_COUNT) && TEXTURE_COUNT > 0
    c *= texture(textures[0], uv * texture_scale[0]).rgb;
#endif
#if defined(TEXTURE_COUNT) && TEXTURE_COUNT > 1
    c *= texture(textures[1], uv * texture_scale[1]).rgb;
#endif
#if defined(TEXTURE_COUNT) && TEXTURE_COUNT > 2
    c *= texture(textures[2], uv * texture_scale[2]).rgb;
#endif
#if defined(TEXTURE_COUNT) && TEXTURE_COUNT > 3
    c *= texture(textures[3], uv * texture_scale[3]).rgb;
#endif
    return c;
}
#endif
