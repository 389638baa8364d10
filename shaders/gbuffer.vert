#version 460
// The G-buffer pass: positions are already in world space.
layout(location = 0) in vec3 position;
layout(push_constant) uniform PushConstants { mat4 viewProjection; };

void main() { gl_Position = viewProjection * vec4(position, 1.0); }
