#include "gltf_loader.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "gltf_reading.h"
#include "input_file.h"

namespace illum {
namespace {

using namespace gltf;

// Extensions illum reads (a file may require them), and optional ones it
// does not note as ignored: they change nothing a Phong renderer shows.
const std::set<std::string> kReadExtensions = {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                                               "KHR_materials_unlit", "KHR_texture_transform", "KHR_mesh_quantization",
                                               "KHR_materials_transmission", "KHR_materials_ior"};
const std::set<std::string> kIgnoredExtensions = {};

// Reads a parsed file into a Model: its materials, then the nodes of one
// scene with their meshes, cameras and lights.
class Reader : public FileReader {
public:
    Reader(const std::string& path, const tinygltf::Model& gltf, const GltfOptions& options)
        : FileReader(path, gltf), options_(options) {}

    Model read() {
        for (const std::string& ext : gltf_.extensionsRequired)
            if (!kReadExtensions.count(ext)) fail(path_, "requires the unsupported extension " + ext);
        for (const std::string& ext : gltf_.extensionsUsed)
            if (!kReadExtensions.count(ext) && !kIgnoredExtensions.count(ext))
                notes_.push_back(path_ + ": ignores the optional extension " + ext);
        checkBufferViews(*this);
        Model model;
        Materials materials = readMaterials(*this);
        model.materials = std::move(materials.materials);
        if (std::any_of(model.materials.begin(), model.materials.end(),
                        [](const Material& m) { return m.alphaMode == AlphaMode::Blend; }))
            notes_.push_back(path_ + ": blended materials are drawn by stochastic transparency (docs/gltf.md, \"Alpha\"); "
                                     "--samples 16 smooths their grain");
        walkNodes(model);
        model.textures = std::move(materials.textures);
        model.notes = std::move(notes_);
        return model;
    }

private:
    // A primitive read (gltf_geometry.cpp), counted against the vertex
    // limit, and placed by its node's matrix.
    void addPrimitive(const tinygltf::Primitive& prim, const glm::mat4& world, Model& model) {
        std::optional<MeshPart> part = readPrimitive(*this, prim, model.materials);
        if (!part) {
            addStrokes(readStrokePrimitive(*this, prim), world, model);
            return;
        }
        countVertices(part->positions.size());
        transformPart(*part, world);
        model.parts.push_back(std::move(*part));
    }

    void addStrokes(StrokePart strokes, const glm::mat4& world, Model& model) {
        // Drawn as points and segments, each end a vertex of its own (SceneBuilder).
        countVertices(strokes.indices.size());
        for (glm::vec3& p : strokes.positions) p = glm::vec3(world * glm::vec4(p, 1.0f));
        if (strokes.material < 0) strokes.material = defaultMaterial(model);
        if (!texturedStrokesNoted_) {
            const Material& m = model.materials[size_t(strokes.material)];
            if (m.baseColorTexture.index >= 0 || m.emissionTexture.index >= 0) {
                notes_.push_back(path_ + ": draws points and lines in their material's factors and COLOR_0, "
                                         "without its textures");
                texturedStrokesNoted_ = true;
            }
        }
        model.strokes.push_back(std::move(strokes));
    }

    // glTF's default material, for the points and lines that name none, which
    // are drawn in its base colour: white. (Triangles without one keep illum's
    // default coefficients, SceneBuilder's.)
    int defaultMaterial(Model& model) {
        if (defaultMaterial_ < 0) {
            Material m;
            m.kind = MaterialKind::MetallicRoughness;
            defaultMaterial_ = int(model.materials.size());
            model.materials.push_back(m);
        }
        return defaultMaterial_;
    }

    void countVertices(size_t count) {
        totalVertices_ += count;
        if (totalVertices_ > kMaxVertices) fail(path_, "more than " + std::to_string(kMaxVertices) + " vertices");
    }

    glm::mat4 localMatrix(const tinygltf::Node& node, int index) const {
        auto finite = [&](const std::vector<double>& values) {
            for (double v : values)
                if (!std::isfinite(v)) fail(path_, "node " + std::to_string(index) + " has a non-finite transform");
        };
        finite(node.matrix);
        finite(node.translation);
        finite(node.rotation);
        finite(node.scale);
        // Finite as doubles can still overflow the floats the renderer uses.
        auto fitsFloat = [&](const glm::dmat4& m) {
            glm::mat4 single(m);
            for (int i = 0; i < 16; ++i)
                if (!std::isfinite(glm::value_ptr(single)[i]))
                    fail(path_, "node " + std::to_string(index) + " has a transform outside the 32-bit float range");
            return single;
        };
        if (node.matrix.size() == 16) {
            glm::dmat4 m;
            for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = node.matrix[size_t(i)];
            return fitsFloat(m);
        }
        glm::dmat4 m(1.0);
        if (node.translation.size() == 3)
            m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
        if (node.rotation.size() == 4) {
            glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
            if (glm::length(q) == 0.0) fail(path_, "node " + std::to_string(index) + " has a zero rotation quaternion");
            m *= glm::mat4_cast(glm::normalize(q));
        }
        if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
        return fitsFloat(m);
    }

    // Depth-first over the default scene, with an explicit stack and a visited
    // set: a cycle, or a node with two parents, is an error.
    void walkNodes(Model& model) {
        std::vector<int> roots;
        if (options_.scene && *options_.scene >= gltf_.scenes.size())
            fail(path_, "--scene " + std::to_string(*options_.scene) + ": the file has " +
                            std::to_string(gltf_.scenes.size()) + " scene(s)");
        if (!gltf_.scenes.empty()) {
            int scene = options_.scene ? int(*options_.scene) : gltf_.defaultScene >= 0 ? gltf_.defaultScene : 0;
            checkIndex(scene, gltf_.scenes, "scene");
            roots = gltf_.scenes[size_t(scene)].nodes;
        } else {
            std::set<int> children;
            for (const tinygltf::Node& n : gltf_.nodes) children.insert(n.children.begin(), n.children.end());
            for (int i = 0; i < int(gltf_.nodes.size()); ++i)
                if (!children.count(i)) roots.push_back(i);
        }
        struct Entry { int node; glm::mat4 parent; size_t depth; };
        std::vector<Entry> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::mat4(1.0f), 1});
        std::vector<bool> visited(gltf_.nodes.size(), false);
        while (!stack.empty()) {
            Entry e = stack.back();
            stack.pop_back();
            checkIndex(e.node, gltf_.nodes, "node");
            if (visited[size_t(e.node)]) fail(path_, "node " + std::to_string(e.node) + " is reached twice (a cycle in the node graph)");
            visited[size_t(e.node)] = true;
            if (e.depth > kMaxNodeDepth) fail(path_, "node hierarchy deeper than " + std::to_string(kMaxNodeDepth));
            const tinygltf::Node& node = gltf_.nodes[size_t(e.node)];
            glm::mat4 world = e.parent * localMatrix(node, e.node);
            if (node.mesh >= 0 || node.mesh < -1) {
                checkIndex(node.mesh, gltf_.meshes, "mesh");
                for (const tinygltf::Primitive& prim : gltf_.meshes[size_t(node.mesh)].primitives)
                    addPrimitive(prim, world, model);
            }
            if (node.camera >= 0 || node.camera < -1) {
                checkIndex(node.camera, gltf_.cameras, "camera");
                model.cameras.push_back({node.camera, gltf_.cameras[size_t(node.camera)].name, readCamera(node.camera, world)});
            }
            // parseFile checked that the extension names a light by an index in int's range.
            if (auto ext = node.extensions.find("KHR_lights_punctual"); ext != node.extensions.end())
                model.lights.push_back(readLight(ext->second.Get("light").GetNumberAsInt(), world));
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
                stack.push_back({*it, world, e.depth + 1});
        }
    }

    Camera readCamera(int index, const glm::mat4& world) const {
        checkIndex(index, gltf_.cameras, "camera");
        const tinygltf::Camera& c = gltf_.cameras[size_t(index)];
        Camera camera;
        camera.eye = glm::vec3(0.0f);
        camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
        camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
        double znear, zfar;
        if (c.type == "orthographic") {
            camera.orthoHeight = float(2.0 * c.orthographic.ymag);
            znear = c.orthographic.znear;
            zfar = c.orthographic.zfar;
        } else {
            camera.fovYDeg = float(glm::degrees(c.perspective.yfov));
            znear = c.perspective.znear;
            zfar = c.perspective.zfar > 0.0 ? c.perspective.zfar : znear * 1e6;  // 0: infinite
        }
        if (!(znear > 0.0) || !(zfar > znear) || !std::isfinite(zfar) || !(camera.fovYDeg > 0.0f && camera.fovYDeg < 180.0f) ||
            (c.type == "orthographic" && !(camera.orthoHeight > 0.0f)))
            fail(path_, "camera " + std::to_string(index) + " has invalid parameters");
        camera.nearPlane = float(znear);
        camera.farPlane = float(zfar);
        return transformCamera(camera, world);
    }

    Light readLight(int index, const glm::mat4& world) const {
        checkIndex(index, gltf_.lights, "KHR_lights_punctual light");
        const tinygltf::Light& l = gltf_.lights[size_t(index)];
        Light light;
        glm::vec3 colour(1.0f);
        if (l.color.size() == 3) colour = glm::vec3(l.color[0], l.color[1], l.color[2]);
        // glTF's colour and intensity are each >= 0 (their product could hide two negatives).
        if (!(l.intensity >= 0.0) || colour.r < 0 || colour.g < 0 || colour.b < 0)
            fail(path_, "light " + std::to_string(index) + " has an invalid colour or intensity");
        // glTF's diffuse BRDF is base / pi where the model's is k_d (= base):
        // the model's I_l is glTF's intensity / pi for the same radiance.
        light.intensity = colour * float(l.intensity / M_PI);
        light.position = glm::vec3(0.0f);
        light.direction = glm::vec3(0.0f, 0.0f, -1.0f);  // lights shine down their node's -z
        // glTF's inverse-square law, and its range window, which is the model's.
        light.attenuation = glm::vec3(0.0f, 0.0f, 1.0f);
        light.range = float(l.range);
        std::optional<LightType> type = valueNamed(kLightTypeNames, l.type);  // KHR_lights_punctual's names are illum's
        if (!type) fail(path_, "light " + std::to_string(index) + " has unknown type '" + l.type + "'");
        light.type = *type;
        if (light.type == LightType::Spot) {
            double outer = l.spot.outerConeAngle;
            light.cutoffDeg = float(glm::degrees(outer));  // NaN or out of (0, 90] fails lightProblem below
            // glTF fades from the inner to the outer cone; the model has cos^a.
            // a is chosen so that the light is down to a quarter at the outer edge.
            light.exponent = outer < 1e-3 ? 0.0f : float(std::log(0.25) / std::log(std::cos(outer)));
        }
        // The model's rule (lightProblem), in glTF's terms.
        if (std::optional<LightProblem> p = lightProblem(light)) {
            std::string field = p->field, which = "light " + std::to_string(index);
            if (field == "cutoff_deg" || field == "exponent") fail(path_, "spot " + which + " has an invalid cone");
            if (field == "range") fail(path_, which + " has an invalid range");
            fail(path_, which + " has an invalid colour or intensity");
        }
        return transformLight(light, world);
    }

    GltfOptions options_;
    std::vector<std::string> notes_;
    uint64_t totalVertices_ = 0;
    bool texturedStrokesNoted_ = false;
    int defaultMaterial_ = -1;  // defaultMaterial's index in Model::materials, once made
};

}  // namespace

Model loadGltf(const std::string& path, const GltfOptions& options) {
    return loadGltfFromMemory(readInputFile(path, kMaxFileBytes, "larger than 512 MiB"), path, options);
}

Model loadGltfFromMemory(const std::vector<unsigned char>& bytes, const std::string& path, const GltfOptions& options) {
    tinygltf::Model gltf = parseFile(bytes, path);
    Model model = Reader(path, gltf, options).read();
    model.name = std::filesystem::path(path).filename().string();
    return model;
}

}  // namespace illum
