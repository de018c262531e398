// Fast approximate antialiasing, after FXAA 3.11 (quality variant), written
// out step by step. It works on the finished image, so it needs neither
// multisampling nor the scene: it finds pixels on a contrast edge, walks
// along the edge both ways to find where it ends, and from how far this pixel
// is from the end it works out how much the edge covers it; then it reads the
// image once more, moved across the edge by that amount, with linear
// filtering doing the blend.
//
// Needs the source sampled with LINEAR filtering and CLAMP_TO_EDGE.

#include "common.glsl"

uniform vec2 texel;   // (1 / width, 1 / height)

// Skip pixels whose local contrast is below max(EDGE_MIN, EDGE_THRESHOLD * brightest).
const float EDGE_THRESHOLD = 0.125;
const float EDGE_MIN = 0.0312;
// How much of the sub-pixel (single-pixel feature) blend to keep.
const float SUBPIXEL_QUALITY = 0.75;
// Steps of the walk along an edge: one texel at a time, then longer strides.
#define SEARCH_STEPS 12
const float STRIDE[SEARCH_STEPS] = float[](1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0);

// Perceived brightness; the square root brings linear-ish values towards
// perceptual ones, as FXAA expects.
float luma(vec4 color)
{
    return sqrt(luminance(color.rgb, vec3(0.299, 0.587, 0.114)));
}

float luma_at(vec2 uv)
{
    return luma(texture(image, uv));
}

void main()
{
    vec2 uv = v_texcoord;
    vec4 center_color = texture(image, uv);

    // 1. Local contrast from the centre and its four neighbours.
    float luma_c = luma(center_color);
    float luma_d = luma_at(uv + vec2(0.0, -texel.y));
    float luma_u = luma_at(uv + vec2(0.0, texel.y));
    float luma_l = luma_at(uv + vec2(-texel.x, 0.0));
    float luma_r = luma_at(uv + vec2(texel.x, 0.0));
    float luma_min = min(luma_c, min(min(luma_d, luma_u), min(luma_l, luma_r)));
    float luma_max = max(luma_c, max(max(luma_d, luma_u), max(luma_l, luma_r)));
    float luma_range = luma_max - luma_min;
    if (luma_range < max(EDGE_MIN, luma_max * EDGE_THRESHOLD))
    {
        frag_color = center_color;  // not on an edge: leave it alone
        return;
    }

    // 2. The four corners, and whether the edge runs horizontally or vertically.
    float luma_dl = luma_at(uv + vec2(-texel.x, -texel.y));
    float luma_ur = luma_at(uv + vec2(texel.x, texel.y));
    float luma_ul = luma_at(uv + vec2(-texel.x, texel.y));
    float luma_dr = luma_at(uv + vec2(texel.x, -texel.y));

    float luma_du = luma_d + luma_u;
    float luma_lr = luma_l + luma_r;
    float corners_l = luma_dl + luma_ul;
    float corners_d = luma_dl + luma_dr;
    float corners_r = luma_dr + luma_ur;
    float corners_u = luma_ur + luma_ul;

    // Second differences across rows and across columns (a 3 x 3 Sobel-like estimate).
    float edge_horizontal = abs(-2.0 * luma_l + corners_l)
                          + abs(-2.0 * luma_c + luma_du) * 2.0
                          + abs(-2.0 * luma_r + corners_r);
    float edge_vertical = abs(-2.0 * luma_u + corners_u)
                        + abs(-2.0 * luma_c + luma_lr) * 2.0
                        + abs(-2.0 * luma_d + corners_d);
    bool horizontal = edge_horizontal >= edge_vertical;

    // 3. Which side of the pixel the edge is on: the neighbour across it with the steeper gradient.
    float luma_1 = horizontal ? luma_d : luma_l;
    float luma_2 = horizontal ? luma_u : luma_r;
    float gradient_1 = luma_1 - luma_c;
    float gradient_2 = luma_2 - luma_c;
    bool side_1 = abs(gradient_1) >= abs(gradient_2);
    float gradient_scaled = 0.25 * max(abs(gradient_1), abs(gradient_2));

    float step_across = horizontal ? texel.y : texel.x;
    float luma_local_average;
    if (side_1)
    {
        step_across = -step_across;
        luma_local_average = 0.5 * (luma_1 + luma_c);
    }
    else
    {
        luma_local_average = 0.5 * (luma_2 + luma_c);
    }

    // 4. Walk along the edge (on the line between the two pixels) both ways
    //    until the luma leaves the edge's average by more than the gradient.
    vec2 on_edge = uv;
    if (horizontal)
        on_edge.y += step_across * 0.5;
    else
        on_edge.x += step_across * 0.5;
    vec2 step_along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);

    vec2 uv_1 = on_edge - step_along;
    vec2 uv_2 = on_edge + step_along;
    float end_1 = luma_at(uv_1) - luma_local_average;
    float end_2 = luma_at(uv_2) - luma_local_average;
    bool reached_1 = abs(end_1) >= gradient_scaled;
    bool reached_2 = abs(end_2) >= gradient_scaled;
    if (!reached_1) uv_1 -= step_along;
    if (!reached_2) uv_2 += step_along;

    for (int i = 2; i < SEARCH_STEPS && !(reached_1 && reached_2); i++)
    {
        if (!reached_1) end_1 = luma_at(uv_1) - luma_local_average;
        if (!reached_2) end_2 = luma_at(uv_2) - luma_local_average;
        reached_1 = abs(end_1) >= gradient_scaled;
        reached_2 = abs(end_2) >= gradient_scaled;
        if (!reached_1) uv_1 -= step_along * STRIDE[i];
        if (!reached_2) uv_2 += step_along * STRIDE[i];
    }

    // 5. Distance to the nearer end: near an end the edge covers half the
    //    pixel, in the middle of a long edge almost none of it.
    float distance_1 = horizontal ? (uv.x - uv_1.x) : (uv.y - uv_1.y);
    float distance_2 = horizontal ? (uv_2.x - uv.x) : (uv_2.y - uv.y);
    bool towards_1 = distance_1 < distance_2;
    float distance_near = min(distance_1, distance_2);
    float edge_length = distance_1 + distance_2;
    float pixel_offset = 0.5 - distance_near / edge_length;

    // Only if the luma at that end changes the way this pixel does.
    bool center_darker = luma_c < luma_local_average;
    bool good_variation = ((towards_1 ? end_1 : end_2) < 0.0) != center_darker;
    float offset = good_variation ? pixel_offset : 0.0;

    // 6. Sub-pixel aliasing (features one pixel thin): blend by how far the
    //    centre is from the average of its 3 x 3 neighbourhood.
    float luma_average = (1.0 / 12.0) * (2.0 * (luma_du + luma_lr) + corners_l + corners_r);
    float subpixel_1 = clamp(abs(luma_average - luma_c) / luma_range, 0.0, 1.0);
    float subpixel_2 = (-2.0 * subpixel_1 + 3.0) * subpixel_1 * subpixel_1;
    float subpixel = subpixel_2 * subpixel_2 * SUBPIXEL_QUALITY;
    offset = max(offset, subpixel);

    // 7. Read once more, moved across the edge: bilinear filtering blends.
    vec2 final_uv = uv;
    if (horizontal)
        final_uv.y += offset * step_across;
    else
        final_uv.x += offset * step_across;
    frag_color = vec4(texture(image, final_uv).rgb, center_color.a);
}
