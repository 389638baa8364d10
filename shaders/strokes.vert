#version 460
// glTF's points and lines in the G-buffer pass (docs/gltf.md, "Points and
// lines"): each fragment writes, in the triangle id's place, the id bit of
// its kind and its first vertex (ILLUM_ID_*), from which shade.comp takes
// its colour. Unlit, they need nothing else. Built once for each G-buffer
// layout, as gbuffer.vert is, so that the pipelines match their targets.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
layout(location = 0) in vec3 position;
layout(push_constant) uniform PushConstants {
    mat4 viewProjection;
    uint backColours;  // gbuffer.vert's
    uint strokeId;     // ILLUM_ID_POINT or ILLUM_ID_LINE
};
// The provoking vertex's: a line's first end.
layout(location = 0) flat out uint stroke;

void main() {
    gl_Position = viewProjection * vec4(position, 1.0);
    gl_PointSize = 1.0;
    stroke = strokeId | uint(gl_VertexIndex);
}
