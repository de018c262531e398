// 2D textures (chapter 6): up to TEXTURE_COUNT units multiplied in (modulate,
// figure 6.1), texture coordinates from the mesh or generated from the object's position.
#ifndef COMMON_TEXTURING
#define COMMON_TEXTURING

#ifdef TEXTURE_COUNT
uniform sampler2D textures[TEXTURE_COUNT];
uniform vec2 texture_scale[TEXTURE_COUNT];
#endif
uniform int texcoord_mode;  // 0 mesh, 1 planar (xy), 2 spherical, 3 cylindrical

vec2 texcoord_transform(vec2 uv, vec3 p) {
    if (texcoord_mode == 1) return p.xy * 0.5 + 0.5;
    if (texcoord_mode == 2) {
        vec3 d = normalize(p);
        return vec2(atan(d.x, d.z) / 6.28318530718 + 0.5, asin(clamp(d.y, -1.0, 1.0)) / 3.14159265359 + 0.5);
    }
    if (texcoord_mode == 3) return vec2(atan(p.x, p.z) / 6.28318530718 + 0.5, p.y);
    return uv;
}

vec3 texture_color(vec2 uv) {
    vec3 c = vec3(1.0);
#ifdef TEXTURE_COUNT
    for (int i = 0; i < TEXTURE_COUNT; ++i) {
        c *= texture(textures[i], uv * texture_scale[i]).rgb;
    }
#endif
    return c;
}
#endif
