// Picking pass (Listings 10.2, 10.3): attachment 0 holds the object's ID as
// a flat RGB8 colour (0 = background); attachment 1, an integer target, holds
// what the book leaves out: which primitive (triangle, line, point) of the
// draw and which instance drew the pixel. The depth buffer keeps the nearest.
#include "picking/encode.glsl"

#ifdef INSTANCED
flat in uint v_object_id;  // each instance is an object (id.vert.glsl)
#define OBJECT_ID v_object_id
#else
uniform uint object_id;
#define OBJECT_ID object_id
#endif

flat in int v_instance;

layout(location = 0) out vec4 out_id;
layout(location = 1) out ivec2 out_primitive;

void main() {
    out_id = vec4(encode_id(OBJECT_ID), 1.0);
    out_primitive = ivec2(gl_PrimitiveID, v_instance);
}
