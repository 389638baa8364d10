// What illum renders: a camera, lights, materials and one world-space
// triangle list. Scene files, glTF files and built-in scenes all become this
// (scene_builder.h), and the renderer and the CPU reference read only this.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "environment.h"
#include "light.h"
#include "material.h"
#include "named_values.h"

namespace illum {

// --shadows: every light casts shadows, none does, or each as its scene file
// says (Light::shadows; glTF's lights and procedural ones then cast none).
enum class ShadowChoice { On, Off, Scene };
inline constexpr NameTable<ShadowChoice, 3> kShadowChoiceNames{
    {{ShadowChoice::On, "on"}, {ShadowChoice::Off, "off"}, {ShadowChoice::Scene, "scene"}}};

// `lights` with Light::shadows set as `choice` says.
inline std::vector<Light> withShadows(std::vector<Light> lights, ShadowChoice choice) {
    if (choice != ShadowChoice::Scene)
        for (Light& l : lights) l.shadows = choice == ShadowChoice::On;
    return lights;
}

struct Camera {
    glm::vec3 eye{0.0f, 1.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDeg = 45.0f;
    float orthoHeight = 0.0f;  // > 0: orthographic, the view's height in world units
    float nearPlane = 0.1f;
    float farPlane = 100.0f;
    // Made by fitCamera: a command refits it to the shape of the view it
    // renders (fittedToView), so that a narrow view frames the bounds too.
    bool fitted = false;
};

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 texcoord{0.0f};   // TEXCOORD_0
    glm::vec2 texcoord1{0.0f};  // TEXCOORD_1
    glm::vec4 colour{1.0f};     // COLOR_0: rgb scales the base colour (k_a and k_d), a the alpha
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz unit tangent, w bitangent sign (normal maps)
    uint32_t material = 0;
    // How wide the fan of triangles around the vertex is in texture
    // coordinates, sqrt(2 x their mean area there), in the set its
    // material's metallic-roughness texture reads; 0 where it has none.
    // Gouraud reads that texture at the vertex over this footprint
    // (docs/design.md, "Textures at the points"). SceneBuilder::finish sets it.
    float texcoordFootprint = 0.0f;
};

// What a stroke is: glTF's points, or its lines (LINES, LINE_LOOP, LINE_STRIP).
enum class StrokeKind { Points, Lines };

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 centre() const { return (min + max) * 0.5f; }
    float radius() const { return glm::length(max - min) * 0.5f; }
};

// One placed model: a scene file's object, a glTF file, a built-in scene's
// part. Its triangles run from firstTriangle to the next object's.
struct SceneObject {
    std::string name;
    uint32_t firstTriangle = 0;
};

// What SCENE named. A glTF model gets the defaults its format's viewers
// use (the Khronos PBR Neutral tone map); the rest keep illum's own.
enum class SceneSource { Builtin, SceneFile, Model };

struct Scene {
    SceneSource source = SceneSource::SceneFile;
    Camera camera;
    glm::vec3 ambient{0.1f};
    glm::vec3 background{0.0f};
    // Light from the surroundings (--environment; docs/design.md,
    // "Environment light"): nullptr for none, the constant ambient alone.
    std::shared_ptr<const Environment> environment;
    // What a scene file's "environment" names ("none", "room" or a .hdr's
    // path, a relative one joined to the scene file's folder), "" where it names none.
    std::string environmentChoice;
    // The background: the environment (where there is one), blurred by
    // this much, from 0 (sharp) to 1 (its widest lobe); or without one, or
    // with --background colour, `background`.
    bool environmentBackground = true;
    float backgroundBlur = 0.0f;
    std::vector<Light> lights;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Vertex> vertices;   // world space
    std::vector<uint32_t> indices;  // triangle list
    // glTF's points and lines (StrokePart, model.h), drawn unlit: each of
    // their vertices has the colour drawn there in Vertex::colour's rgb
    // (strokeColour, material_mapping.h), and no triangle uses it.
    std::vector<uint32_t> points;  // a vertex per point
    std::vector<uint32_t> lines;   // a segment's first vertex; the vertex after it is its other end
    Bounds bounds;                  // of the vertices
    std::vector<SceneObject> objects;  // in triangle order
    std::vector<std::string> notes; // one line each: what a model has that illum ignores (Model::notes)

    size_t triangleCount() const { return indices.size() / 3; }
    // The object a triangle belongs to (index into objects), or -1 where none is recorded.
    int objectOf(uint32_t triangle) const {
        int found = -1;
        for (size_t i = 0; i < objects.size() && objects[i].firstTriangle <= triangle; ++i) found = int(i);
        return found;
    }
};

}  // namespace illum
