// Section 10.3: an object's identifier as a flat colour. 24 bits split into
// three bytes, one per channel of an RGB8 target: exact, because the
// conversion to an 8-bit normalised channel rounds v/255 back to v (no
// blending, multisampling, sRGB or dithering may touch these pixels).
vec3 encode_id(uint id) {
    uvec3 bytes = uvec3(id, id >> 8u, id >> 16u) & uvec3(255u);
    return vec3(bytes) / 255.0;
}
