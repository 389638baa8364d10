#version 460
// The G-buffer is a visibility buffer: the triangle id (+1, 0 is background)
// of the nearest surface. shade.comp recovers position, normal, texture
// coordinates and barycentrics from it, for all three shading methods.
layout(location = 0) out uint triangleId;

void main() { triangleId = uint(gl_PrimitiveID) + 1u; }
