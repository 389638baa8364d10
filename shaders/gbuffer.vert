#version 460
// The G-buffer pass: positions are already in world space. The material,
// texture coordinates and vertex alpha go on to gbuffer.frag, which reads
// them only when it tests its fragments (FACE_TESTS there). Built a second
// time with ILLUM_WRITE_ATTRIBUTES, for the attributes layout, which also
// passes on the position and the vertex normal to be interpolated.
layout(location = 0) in vec3 position;
layout(location = 1) in float material;     // Vertex::normal.w
layout(location = 2) in vec4 texcoord;      // TEXCOORD_0 and _1
layout(location = 3) in float vertexAlpha;  // Vertex::colour.w
layout(push_constant) uniform PushConstants { mat4 viewProjection; };
layout(location = 0) flat out uint fragmentMaterial;
layout(location = 1) out vec4 fragmentTexcoord;
layout(location = 2) out float fragmentAlpha;
#ifdef ILLUM_WRITE_ATTRIBUTES
layout(location = 4) in vec3 normal;        // Vertex::normal.xyz
layout(location = 3) out vec3 fragmentPosition;
layout(location = 4) out vec3 fragmentNormal;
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
}
