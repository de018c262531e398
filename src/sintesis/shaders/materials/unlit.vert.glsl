// Chapters 1–4: transform the vertex (Listing 1.2 plus the model-view-projection
// of chapter 4) and pass a flat or per-vertex colour through (Exercise 2.3);
// textures, when the material has them, multiply the colour (chapter 6).
#include "common/texturing.glsl"
#include "common/switches.glsl"

#include "common/instancing.glsl"
#include "passes/clip_plane.glsl"
#if defined(ANIMATE_DISPLACE) || defined(ANIMATE_NOISE3D)
#include "materials/features/animate_vertex.glsl"
#endif

in vec3 in_position;
in vec4 in_color;
in vec2 in_texcoord;
#ifdef ANIMATE_DISPLACE
in vec3 in_normal;
#endif

uniform mat4 view;
uniform mat4 projection;
uniform vec4 color;
uniform float point_size;

out vec4 v_color;
#if HAS_TEXCOORD
out vec2 v_texcoord;
#endif
#ifdef SOLID_TEXTURE
out vec3 v_object;  // object-space position: the solid texture's coordinates (Listing 8.4)
#endif

void main() {
    v_color = use_vertex_color ? vec4(in_color.rgb, in_color.a * color.a) : color;
#if HAS_TEXCOORD
    v_texcoord = texcoord_transform(in_texcoord, in_position);
#endif
    gl_PointSize = point_size;
#ifdef SOLID_TEXTURE
    v_object = in_position;
#endif
    vec3 p = in_position;
#ifdef ANIMATE_DISPLACE
    p = animate_displace(p, in_normal, in_texcoord);  // Listing 12.1
    v_base = (view * MODEL * vec4(in_position, 1.0)).xyz;
    v_noise_uv = in_texcoord;
#endif
#ifdef ANIMATE_NOISE3D
    v_anim_object = in_position;
#endif
    vec4 W = MODEL * vec4(p, 1.0);
    apply_clip_plane(W);
    gl_Position = projection * view * W;
}
