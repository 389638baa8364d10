// A mesh source before it is placed in a scene: what a glTF file or a
// built-in mesh yields. scene_builder.h places models into a Scene.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

#include "scene.h"

namespace illum {

struct MeshPart {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;    // empty: computed when placed (averaged face normals)
    std::vector<glm::vec2> texcoords;  // TEXCOORD_0; empty: all (0, 0)
    std::vector<glm::vec2> texcoords1; // TEXCOORD_1; likewise
    std::vector<glm::vec4> colours;    // COLOR_0 (VEC3: alpha 1); empty: all (1, 1, 1, 1)
    std::vector<glm::vec4> tangents;   // TANGENT: xyz unit, w the bitangent's sign; empty: none (no normal map)
    std::vector<uint32_t> indices;     // triangle list, each below positions.size()
    int material = -1;                 // into Model::materials; -1: the default material
};

// glTF's POINTS, LINES, LINE_LOOP and LINE_STRIP: drawn unlit, a pixel
// wide, in their material's base colour times COLOR_0, plus its emission
// (docs/gltf.md, "Points and lines").
struct StrokePart {
    StrokeKind kind = StrokeKind::Points;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec4> colours;  // COLOR_0; empty: all (1, 1, 1, 1)
    std::vector<uint32_t> indices;   // Points: one per point; Lines: two per segment (loops and strips as lists)
    int material = -1;               // into Model::materials; -1: the default material
};

// A camera that a file places (glTF: a node with a camera), in model space.
struct ModelCamera {
    int index = 0;     // glTF's camera index
    std::string name;  // glTF's camera name, or ""
    Camera camera;
};

struct Model {
    std::string name;  // how explanations name it (SceneObject): a file name, a built-in mesh, a scene object
    std::vector<MeshPart> parts;
    std::vector<StrokePart> strokes;
    std::vector<Material> materials;
    std::vector<Texture> textures;    // the materials' texture indices index these
    std::vector<Light> lights;        // KHR_lights_punctual, in model space
    std::vector<ModelCamera> cameras; // every placed camera of the scene read, in node order
    std::vector<std::string> notes;   // one line each: what the file has that illum ignores
};

// Applies `transform` to positions, normals (by the inverse transpose) and
// tangents; a mirroring transform reverses the winding so faces keep their
// facing, and flips the tangents' w so bitangents keep theirs.
void transformPart(MeshPart& part, const glm::mat4& transform);

// Per-vertex normals as the model defines them for meshes without normals:
// the normalised sum of the unit normals of the faces around each vertex.
std::vector<glm::vec3> averagedFaceNormals(const std::vector<glm::vec3>& positions,
                                           const std::vector<uint32_t>& indices);

// Tangents where a model has none, as glTF asks (MikkTSpace's definition, in
// a small form): per face, the direction of increasing u and of decreasing v
// (glTF's v runs down the image, its normal maps' green up); summed at each
// vertex weighted by the face's angle there; then made perpendicular to the
// vertex normal, with w = -1 where the v direction is mirrored.
std::vector<glm::vec4> generatedTangents(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                         const std::vector<glm::vec2>& texcoords, const std::vector<uint32_t>& indices);

Light transformLight(Light light, const glm::mat4& transform);
Camera transformCamera(Camera camera, const glm::mat4& transform);

}  // namespace illum
