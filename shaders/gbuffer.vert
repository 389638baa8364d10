#version 460
// The G-buffer pass: positions are already in world space. The material,
// texture coordinates and vertex alpha go on to gbuffer.frag, which reads
// them only when it tests its fragments (FACE_TESTS there). Built a second
// time with ILLUM_WRITE_ATTRIBUTES, for the attributes layout, which also
// passes on the position and the vertex normal to be interpolated; and a
// third with ILLUM_WRITE_COLOURS, which passes on instead the vertex's
// colours that light_points.comp made before this pass: Gouraud's
// interpolation done by the rasteriser (rasterInterpolatesColours).
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
layout(location = 0) in vec3 position;
layout(location = 1) in float material;     // Vertex::normal.w
layout(location = 2) in vec4 texcoord;      // TEXCOORD_0 and _1
layout(location = 3) in float vertexAlpha;  // Vertex::colour.w
layout(push_constant) uniform PushConstants {
    mat4 viewProjection;
    uint backColours;  // where pointLighting's colours for the faces seen from behind start; 0: none
};
layout(location = 0) flat out uint fragmentMaterial;
layout(location = 1) out vec4 fragmentTexcoord;
layout(location = 2) out float fragmentAlpha;
#ifdef ILLUM_WRITE_ATTRIBUTES
layout(location = 4) in vec3 normal;        // Vertex::normal.xyz
layout(location = 3) out vec3 fragmentPosition;
layout(location = 4) out vec3 fragmentNormal;
#endif
#ifdef ILLUM_WRITE_COLOURS
layout(std430, set = 0, binding = ILLUM_BINDING_POINT_LIGHTING) readonly buffer PointLighting { vec4 pointLighting[]; };
layout(location = 5) out vec3 fragmentFrontColour;
layout(location = 6) out vec3 fragmentBackColour;
#endif

void main() {
    gl_Position = viewProjection * vec4(position, 1.0);
    fragmentMaterial = uint(material);
    fragmentTexcoord = texcoord;
    fragmentAlpha = vertexAlpha;
#ifdef ILLUM_WRITE_ATTRIBUTES
    fragmentPosition = position;
    fragmentNormal = normal;
#endif
#ifdef ILLUM_WRITE_COLOURS
    // light_points.comp's slots: a vertex's colour at 2 i, its flipped normal's at backColours + 2 i.
    uint vertex = uint(gl_VertexIndex);
    fragmentFrontColour = pointLighting[2u * vertex].rgb;
    fragmentBackColour = backColours != 0u ? pointLighting[backColours + 2u * vertex].rgb : vec3(0.0);
#endif
}
