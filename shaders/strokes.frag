#version 460
// strokes.vert's fragments: the id alone. The attributes layout's other
// targets get zeros, which shade.comp does not read where the id is a
// stroke's.
layout(location = 0) flat in uint stroke;
layout(location = 0) out uint triangleId;
#if defined(ILLUM_WRITE_ATTRIBUTES) || defined(ILLUM_WRITE_COLOURS)
layout(location = 1) out vec4 positionMaterial;
#endif
#ifdef ILLUM_WRITE_ATTRIBUTES
layout(location = 2) out vec4 normalFacing;
#endif

void main() {
    triangleId = stroke;
#if defined(ILLUM_WRITE_ATTRIBUTES) || defined(ILLUM_WRITE_COLOURS)
    positionMaterial = vec4(0.0);
#endif
#ifdef ILLUM_WRITE_ATTRIBUTES
    normalFacing = vec4(0.0);
#endif
}
