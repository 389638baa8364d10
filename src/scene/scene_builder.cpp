#include "scene_builder.h"

#include <algorithm>
#include <cmath>

#include "errors.h"
#include "material_mapping.h"
#include "mipmaps.h"
#include "scene_checks.h"

namespace illum {

void SceneBuilder::addModel(const Model& model, const glm::mat4& transform, const std::optional<Material>& override,
                            std::optional<bool> doubleSided) {
    uint64_t vertices = geometry_.vertices.size(), indices = geometry_.indices.size();
    for (const MeshPart& part : model.parts) {
        vertices += part.positions.size();
        indices += part.indices.size();
    }
    for (const StrokePart& part : model.strokes) vertices += part.indices.size();
    if (vertices > kMaxSceneVertices || indices / 3 > kMaxSceneTriangles)
        throw Error("the scene would have " + std::to_string(vertices) + " vertices and " + std::to_string(indices / 3) +
                    " triangles, over the limit of " + std::to_string(kMaxSceneVertices) + " of each");

    uint32_t textureBase = uint32_t(geometry_.textures.size());
    uint32_t materialBase = uint32_t(geometry_.materials.size());
    if (override) {
        geometry_.materials.push_back(*override);
    } else {
        geometry_.textures.insert(geometry_.textures.end(), model.textures.begin(), model.textures.end());
        for (Material m : model.materials) {
            for (TextureSlot* slot : textureSlots(m))
                if (slot->index >= 0) slot->index += int(textureBase);
            geometry_.materials.push_back(m);
        }
        geometry_.materials.push_back(Material{});  // for parts without a material
    }
    uint32_t defaultMaterial = uint32_t(geometry_.materials.size()) - 1;
    geometry_.objects.push_back({model.name.empty() ? "object " + std::to_string(geometry_.objects.size()) : model.name,
                                 uint32_t(geometry_.indices.size() / 3)});
    if (doubleSided)
        for (size_t m = materialBase; m < geometry_.materials.size(); ++m) geometry_.materials[m].doubleSided = *doubleSided;

    for (const MeshPart& source : model.parts) {
        MeshPart part = source;
        transformPart(part, transform);
        if (part.normals.empty()) part.normals = averagedFaceNormals(part.positions, part.indices);
        uint32_t material = (override || part.material < 0) ? defaultMaterial
                                                            : materialBase + uint32_t(part.material);
        uint32_t base = uint32_t(geometry_.vertices.size());
        for (size_t i = 0; i < part.positions.size(); ++i) {
            Vertex v;
            v.position = part.positions[i];
            v.normal = part.normals[i];
            if (!part.texcoords.empty()) v.texcoord = part.texcoords[i];
            if (!part.texcoords1.empty()) v.texcoord1 = part.texcoords1[i];
            if (!part.tangents.empty()) v.tangent = part.tangents[i];
            // A material given in the scene file replaces the model's look, vertex colours too.
            if (!part.colours.empty() && !override) v.colour = part.colours[i];
            v.material = material;
            geometry_.vertices.push_back(v);
        }
        for (uint32_t index : part.indices) geometry_.indices.push_back(base + index);
    }
    // Each point, and each end of each segment, a vertex of its own, in the colour drawn there.
    for (const StrokePart& part : model.strokes) {
        uint32_t material = (override || part.material < 0) ? defaultMaterial : materialBase + uint32_t(part.material);
        glm::vec3 colour = strokeColour(geometry_.materials[material]);
        for (size_t i = 0; i < part.indices.size(); ++i) {
            uint32_t index = part.indices[i];
            Vertex v;
            v.position = glm::vec3(transform * glm::vec4(part.positions[index], 1.0f));
            glm::vec3 vertexColour = part.colours.empty() || override ? glm::vec3(1.0f) : glm::vec3(part.colours[index]);
            v.colour = glm::vec4(colour * vertexColour, 1.0f);
            v.material = material;
            uint32_t at = uint32_t(geometry_.vertices.size());
            geometry_.vertices.push_back(v);
            if (part.kind == StrokeKind::Points) geometry_.points.push_back(at);
            else if (i % 2 == 0) geometry_.lines.push_back(at);
        }
    }
    geometry_.notes.insert(geometry_.notes.end(), model.notes.begin(), model.notes.end());
    for (const Light& light : model.lights) modelLights_.push_back(transformLight(light, transform));
    for (ModelCamera placed : model.cameras) {
        placed.camera = transformCamera(placed.camera, transform);
        modelCameras_.push_back(std::move(placed));
    }
}

namespace {

// Vertex::texcoordFootprint for every vertex of a triangle whose material
// reads a metallic-roughness texture: the mean area of its fan in that
// texture's coordinate set, as the width of a square of twice that area
// (flat's footprint for a face of that area, light_points.comp).
void setTexcoordFootprints(Scene& scene) {
    std::vector<double> area(scene.vertices.size(), 0.0);
    std::vector<uint32_t> faces(scene.vertices.size(), 0);
    for (size_t t = 0; t + 2 < scene.indices.size(); t += 3) {
        const uint32_t* idx = &scene.indices[t];
        const Material& m = scene.materials[scene.vertices[idx[0]].material];
        if (m.kind != MaterialKind::MetallicRoughness || m.metallicRoughnessTexture.index < 0) continue;
        auto uv = [&](int k) {
            const Vertex& v = scene.vertices[idx[k]];
            return glm::dvec2(m.metallicRoughnessTexture.texCoord == 1 ? v.texcoord1 : v.texcoord);
        };
        const double faceArea = texcoordTriangleArea(uv(0), uv(1), uv(2));
        for (int k = 0; k < 3; ++k) area[idx[k]] += faceArea, ++faces[idx[k]];
    }
    for (size_t i = 0; i < scene.vertices.size(); ++i)
        scene.vertices[i].texcoordFootprint = faces[i] ? float(pointFootprintWidth(area[i] / faces[i])) : 0.0f;
}

}  // namespace

void SceneBuilder::finish(Scene& scene) {
    scene.vertices = std::move(geometry_.vertices);
    scene.indices = std::move(geometry_.indices);
    scene.points = std::move(geometry_.points);
    scene.lines = std::move(geometry_.lines);
    scene.materials = std::move(geometry_.materials);
    scene.textures = std::move(geometry_.textures);
    scene.notes = std::move(geometry_.notes);
    scene.objects = std::move(geometry_.objects);
    if (scene.materials.empty()) scene.materials.push_back(Material{});
    setTexcoordFootprints(scene);
    Bounds bounds;
    if (!scene.vertices.empty()) {
        bounds.min = bounds.max = scene.vertices.front().position;
        for (const Vertex& v : scene.vertices) {
            bounds.min = glm::min(bounds.min, v.position);
            bounds.max = glm::max(bounds.max, v.position);
        }
    }
    scene.bounds = bounds;
}

std::optional<Camera> chosenCamera(const std::string& choice, const std::vector<ModelCamera>& cameras,
                                   const Scene& scene) {
    if (choice.empty()) return std::nullopt;
    if (choice == "fit") return fitCamera(scene);
    std::string flag = "--camera " + choice + ": ";
    if (cameras.empty()) throw Error(flag + "the scene places no camera to choose (use fit, or leave --camera out)");
    bool isIndex = std::all_of(choice.begin(), choice.end(), [](char c) { return c >= '0' && c <= '9'; });
    for (const ModelCamera& c : cameras)
        if (isIndex ? std::to_string(c.index) == choice : c.name == choice) return c.camera;
    std::vector<const ModelCamera*> byIndex;
    for (const ModelCamera& c : cameras) byIndex.push_back(&c);
    std::stable_sort(byIndex.begin(), byIndex.end(), [](auto* a, auto* b) { return a->index < b->index; });
    std::string known;
    for (const ModelCamera* c : byIndex)
        known += (known.empty() ? "" : ", ") + std::to_string(c->index) + (c->name.empty() ? "" : " '" + c->name + "'");
    throw Error(flag + "no camera of that " + (isIndex ? "index" : "name") + " is placed in the scene (placed: " +
                known + ")");
}

Scene sceneFromModel(const Model& model, const std::string& cameraChoice) {
    return sceneFromModel(Model(model), cameraChoice);
}

Scene sceneFromModel(Model&& model, const std::string& cameraChoice) {
    // The textures (a model's 2048 x 2048 images are 16 MB each) move to the
    // scene rather than being copied: the builder's one model, their indices stay.
    std::vector<Texture> textures = std::move(model.textures);
    model.textures.clear();
    SceneBuilder builder;
    builder.addModel(model, glm::mat4(1.0f), std::nullopt);
    Scene scene;
    builder.finish(scene);
    scene.textures = std::move(textures);
    const std::vector<ModelCamera>& cameras = builder.modelCameras();
    if (std::optional<Camera> chosen = chosenCamera(cameraChoice, cameras, scene))
        scene.camera = *chosen;
    else
        scene.camera = cameras.empty() ? fitCamera(scene) : cameras.front().camera;
    scene.lights = builder.modelLights();
    if (scene.lights.empty()) scene.lights.push_back(defaultLight(scene.camera));
    return scene;
}

namespace {

// The fitted camera's view: from the front (+z, toward -z, glTF's "front")
// and this far above the horizontal, so that a floor or any flat, level
// part is seen from above rather than edge-on (docs/design.md, "The fitted
// camera").
constexpr double kFitElevationDeg = 10.0;
// The fraction of the view's width or height the model spans, whichever it
// fills first.
constexpr double kFitFill = 0.9;

// The camera that frames the whole of `bounds` by its bounding sphere: for
// a scene with no vertices.
Camera sphereFit(const Bounds& bounds, float aspect, const glm::dvec3& back) {
    Camera camera;
    camera.fitted = true;
    float radius = std::max(bounds.radius(), 1e-3f);
    camera.target = bounds.centre();
    float halfY = glm::radians(camera.fovYDeg) * 0.5f;
    float halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-3f));
    float distance = radius / std::sin(std::min(halfX, halfY)) * 1.05f;
    camera.eye = camera.target + glm::vec3(back) * distance;
    camera.nearPlane = std::max(distance - radius * 1.5f, distance * 1e-3f);
    camera.farPlane = distance + radius * 1.5f;
    return camera;
}

}  // namespace

Camera fitCamera(const Scene& scene, float aspect) {
    const double elevation = glm::radians(kFitElevationDeg);
    const glm::dvec3 back(0.0, std::sin(elevation), std::cos(elevation));  // from the model toward the eye
    if (scene.vertices.empty()) return sphereFit(scene.bounds, aspect, back);
    Camera camera;
    camera.fitted = true;
    camera.fovYDeg = 45.0f;
    const glm::dvec3 forward = -back, right(1.0, 0.0, 0.0), up = glm::cross(right, forward);
    // In the camera's axes a vertex (x, y, z) is inside the view, `kFitFill`
    // of the way to its edges, when |x - ex| <= a (z - ez) and |y - ey| <=
    // b (z - ez), for the eye (ex, ey, ez). The nearest eye that keeps every
    // vertex inside is, for each axis alone, where its two bounds on ez
    // meet: ez <= min(z - x / a) + ex / a and ez <= min(z + x / a) - ex / a.
    // The tighter axis then sets ez, and the model spans kFitFill of it,
    // centred; the other axis has room to spare, centred too.
    const double tanY = std::tan(glm::radians(double(camera.fovYDeg)) * 0.5);
    const double a = kFitFill * tanY * std::max(double(aspect), 1e-3), b = kFitFill * tanY;
    double x1 = HUGE_VAL, x2 = HUGE_VAL, y1 = HUGE_VAL, y2 = HUGE_VAL, nearest = HUGE_VAL, farthest = -HUGE_VAL;
    for (const Vertex& v : scene.vertices) {
        glm::dvec3 p(v.position);
        double x = glm::dot(p, right), y = glm::dot(p, up), z = glm::dot(p, forward);
        x1 = std::min(x1, z - x / a);
        x2 = std::min(x2, z + x / a);
        y1 = std::min(y1, z - y / b);
        y2 = std::min(y2, z + y / b);
        nearest = std::min(nearest, z);
        farthest = std::max(farthest, z);
    }
    double ex = a * (x2 - x1) * 0.5, ey = b * (y2 - y1) * 0.5;
    const double radius = std::max(double(scene.bounds.radius()), 1e-3);
    // Keep the nearest vertex a little in front of the eye (a model that is
    // one point, or one line along the view, would otherwise put it there).
    double ez = std::min(std::min(x1 + x2, y1 + y2) * 0.5, nearest - 0.05 * radius);
    // Nearer than an axis's own meeting point would put the eye, that
    // axis's projection is centred by (ex or ey) where its far sides balance.
    auto centred = [&](const glm::dvec3& axis, double guess) {
        double low = guess - 4.0 * radius, high = guess + 4.0 * radius;
        for (int step = 0; step < 48; ++step) {
            double at = (low + high) * 0.5, most = -HUGE_VAL, least = HUGE_VAL;
            for (const Vertex& v : scene.vertices) {
                glm::dvec3 p(v.position);
                double s = (glm::dot(p, axis) - at) / (glm::dot(p, forward) - ez);
                most = std::max(most, s);
                least = std::min(least, s);
            }
            (most + least > 0.0 ? low : high) = at;
        }
        return (low + high) * 0.5;
    };
    if (ez < (x1 + x2) * 0.5) ex = centred(right, ex);
    if (ez < (y1 + y2) * 0.5) ey = centred(up, ey);
    const glm::dvec3 eye = ex * right + ey * up + ez * forward;
    const glm::dvec3 centre(scene.bounds.centre());
    camera.eye = glm::vec3(eye);
    // The target at the model's middle depth, where the demo orbits.
    camera.target = glm::vec3(eye + forward * glm::dot(centre - eye, forward));
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.nearPlane = float((nearest - ez) * 0.5);
    camera.farPlane = float((farthest - ez) * 1.5 + radius);
    return camera;
}

Camera fittedToView(const Camera& camera, const Scene& scene, uint32_t width, uint32_t height) {
    if (!camera.fitted || width == 0 || height == 0) return camera;
    return fitCamera(scene, float(width) / float(height));
}

Camera widenedForPanels(const Camera& camera, uint32_t panels) {
    if (camera.fitted || panels <= 1) return camera;
    Camera wide = camera;
    if (wide.orthoHeight > 0.0f) {
        wide.orthoHeight *= float(panels);
    } else {
        // The same horizontal half-angle in a view 1/panels as wide: tan(halfY) grows by `panels`.
        // (Capped short of 180 degrees, where the projection breaks down.)
        double halfY = std::atan(std::tan(glm::radians(double(camera.fovYDeg)) * 0.5) * panels);
        wide.fovYDeg = float(std::min(glm::degrees(2.0 * halfY), 170.0));
    }
    return wide;
}

Light defaultLight(const Camera& camera) {
    glm::vec3 forward = glm::normalize(camera.target - camera.eye);
    glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    glm::vec3 up = glm::cross(right, forward);
    Light light;
    light.type = LightType::Directional;
    light.direction = glm::normalize(forward - 0.8f * up + 0.5f * right);
    light.intensity = glm::vec3(1.0f);
    return light;
}

namespace {

// splitmix64: tiny, and the same sequence on every platform (unlike the
// standard distributions, whose results the C++ standard leaves open).
struct SeededRandom {
    uint64_t state;
    uint64_t next() {
        uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    float uniform() { return float(next() >> 40) / float(1ull << 24); }  // [0, 1)
};

}  // namespace

void addProceduralLights(Scene& scene, uint32_t count, uint64_t seed) {
    SeededRandom random{seed};
    glm::vec3 extent = glm::max(scene.bounds.max - scene.bounds.min, glm::vec3(1e-3f));
    glm::vec3 low = scene.bounds.min - 0.1f * extent;
    glm::vec3 high = scene.bounds.max + glm::vec3(0.1f, 0.5f, 0.1f) * extent;
    float radius = std::max(scene.bounds.radius(), 1e-3f);
    // The total stays about that of one unit light, whatever the count.
    float share = 3.0f / float(std::max(count, 1u));
    for (uint32_t i = 0; i < count; ++i) {
        Light light;
        light.type = LightType::Point;
        light.position = glm::mix(low, high, glm::vec3(random.uniform(), random.uniform(), random.uniform()));
        glm::vec3 colour(0.3f + 0.7f * random.uniform(), 0.3f + 0.7f * random.uniform(),
                         0.3f + 0.7f * random.uniform());
        light.intensity = colour * share;
        light.attenuation = glm::vec3(1.0f, 0.0f, 0.0f);
        light.range = radius;
        scene.lights.push_back(light);
    }
}

}  // namespace illum
