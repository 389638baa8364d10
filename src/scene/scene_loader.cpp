#include "scene_loader.h"

#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "builtin_meshes.h"
#include "builtin_scenes.h"
#include "environment_sources.h"
#include "errors.h"
#include "gltf_loader.h"
#include "input_file.h"
#include "json_depth.h"
#include "scene_checks.h"
#include "scene_builder.h"
#include "startup_phases.h"

namespace illum {
namespace {

using nlohmann::json;

constexpr uintmax_t kMaxSceneFileBytes = 64ull << 20;

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Reads one JSON object, remembering where it is, so every error can say
// "<file>: objects[1].material.ns: must be >= 0".
class Reader {
public:
    Reader(const json& value, std::string file, std::string where)
        : value_(value), file_(std::move(file)), where_(std::move(where)) {
        if (!value_.is_object()) fail("must be an object");
    }

    [[noreturn]] void fail(const std::string& problem) const {
        throw Error(file_ + ": " + (where_.empty() ? "" : where_ + ": ") + problem);
    }
    [[noreturn]] void failAt(const char* key, const std::string& problem) const {
        throw Error(file_ + ": " + path(key) + ": " + problem);
    }

    std::string path(const char* key) const { return where_.empty() ? key : where_ + "." + key; }
    bool has(const char* key) const { return value_.contains(key); }
    const json& raw(const char* key) const { return value_.at(key); }
    Reader child(const char* key) const { return Reader(value_.at(key), file_, path(key)); }

    void allowOnly(std::initializer_list<const char*> keys) const {
        std::set<std::string> allowed(keys.begin(), keys.end());
        for (const auto& [key, _] : value_.items())
            if (!allowed.count(key)) fail("unknown key '" + key + "'");
    }

    double number(const char* key, double fallback) const {
        if (!has(key)) return fallback;
        const json& v = value_.at(key);
        if (!v.is_number()) failAt(key, "must be a number");
        double d = v.get<double>();
        if (!std::isfinite(d) || std::abs(d) > 3.0e38) failAt(key, "must be a finite number within the 32-bit float range");
        return d;
    }
    double required(const char* key) const {
        if (!has(key)) fail("missing '" + std::string(key) + "'");
        return number(key, 0.0);
    }
    glm::vec3 vec3(const char* key, glm::vec3 fallback) const {
        if (!has(key)) return fallback;
        return toVec3(value_.at(key), path(key));
    }
    glm::vec3 nonNegative3(const char* key, glm::vec3 fallback) const {
        glm::vec3 v = vec3(key, fallback);
        if (v.x < 0 || v.y < 0 || v.z < 0) failAt(key, "must not be negative");
        return v;
    }
    glm::vec3 direction(const char* key, glm::vec3 fallback) const {
        glm::vec3 v = vec3(key, fallback);
        if (!(glm::length(v) > 0.0f)) failAt(key, "must not be a zero vector");
        return glm::normalize(v);
    }
    std::optional<bool> boolean(const char* key) const {
        if (!has(key)) return std::nullopt;
        if (!value_.at(key).is_boolean()) failAt(key, "must be true or false");
        return value_.at(key).get<bool>();
    }
    // An array of arrays of 3 numbers (positions, normals).
    std::vector<glm::vec3> vec3List(const char* key) const {
        const json& v = value_.at(key);
        if (!v.is_array()) failAt(key, "must be an array of [x, y, z] arrays");
        std::vector<glm::vec3> out;
        for (size_t i = 0; i < v.size(); ++i) out.push_back(toVec3(v[i], path(key) + "[" + std::to_string(i) + "]"));
        return out;
    }
    std::string string(const char* key) const {
        if (!has(key)) fail("missing '" + std::string(key) + "'");
        if (!value_.at(key).is_string()) failAt(key, "must be a string");
        return value_.at(key).get<std::string>();
    }

private:
    // `where` names v in errors.
    glm::vec3 toVec3(const json& v, const std::string& where) const {
        auto bad = [&](const char* problem) { throw Error(file_ + ": " + where + ": " + problem); };
        if (!v.is_array() || v.size() != 3) bad("must be an array of 3 numbers");
        glm::vec3 out;
        for (int i = 0; i < 3; ++i) {
            if (!v[i].is_number()) bad("must be an array of 3 numbers");
            double d = v[i].get<double>();
            if (!std::isfinite(d) || std::abs(d) > 3.0e38) bad("must hold finite numbers within the 32-bit float range");
            out[i] = float(d);
        }
        return out;
    }

    const json& value_;
    std::string file_;
    std::string where_;
};

Camera readCamera(const Reader& r) {
    r.allowOnly({"eye", "target", "up", "fov_y_deg", "ortho_height", "near", "far"});
    Camera c;
    c.eye = r.vec3("eye", c.eye);
    c.target = r.vec3("target", c.target);
    c.up = r.direction("up", c.up);
    if (!(glm::length(c.target - c.eye) > 0.0f)) r.fail("eye and target must differ");
    if (glm::length(glm::cross(glm::normalize(c.target - c.eye), c.up)) < 1e-6f)
        r.fail("up must not be parallel to the view direction");
    c.fovYDeg = float(r.number("fov_y_deg", c.fovYDeg));
    if (!(c.fovYDeg > 0.0f && c.fovYDeg < 180.0f)) r.failAt("fov_y_deg", "must be in (0, 180)");
    c.orthoHeight = float(r.number("ortho_height", 0.0));
    if (r.has("ortho_height") && !(c.orthoHeight > 0.0f)) r.failAt("ortho_height", "must be > 0");
    c.nearPlane = float(r.number("near", c.nearPlane));
    c.farPlane = float(r.number("far", c.farPlane));
    if (!(c.nearPlane > 0.0f)) r.failAt("near", "must be > 0");
    if (!(c.farPlane > c.nearPlane)) r.failAt("far", "must be greater than near");
    return c;
}

Material readMaterial(const Reader& r) {
    r.allowOnly({"ka", "kd", "ks", "ns", "emission", "reflect", "transmit", "ior"});
    Material m;
    m.ka = r.nonNegative3("ka", m.ka);
    m.kd = r.nonNegative3("kd", m.kd);
    m.ks = r.nonNegative3("ks", m.ks);
    m.ns = float(r.number("ns", m.ns));
    if (m.ns < 0.0f) r.failAt("ns", "must be >= 0");
    m.emission = r.nonNegative3("emission", m.emission);
    // Whitted's (the local methods ignore them).
    m.reflect = r.nonNegative3("reflect", m.reflect);
    m.transmit = r.nonNegative3("transmit", m.transmit);
    m.ior = float(r.number("ior", m.ior));
    // Past these a refracted ray's direction cancels to nothing in float
    // (and in explain's double) where it meets the surface head-on.
    if (!(m.ior >= 1e-6f && m.ior <= 1e6f)) r.failAt("ior", "must be between 0.000001 and 1000000");
    return m;
}

Light readLight(const Reader& r) {
    std::string type = r.string("type");
    Light l;
    std::optional<LightType> known = valueNamed(kLightTypeNames, type);
    if (!known) r.failAt("type", "unknown light type '" + type + "' (" + namesList(kLightTypeNames, ", ") + ")");
    l.type = *known;
    switch (l.type) {
        case LightType::Directional: r.allowOnly({"type", "direction", "intensity", "shadows"}); break;
        case LightType::Point: r.allowOnly({"type", "position", "intensity", "attenuation", "range", "shadows"}); break;
        case LightType::Spot:
            r.allowOnly({"type", "position", "direction", "cutoff_deg", "exponent", "intensity", "attenuation", "range",
                         "shadows"});
            break;
    }
    l.shadows = r.boolean("shadows").value_or(false);
    l.intensity = r.nonNegative3("intensity", l.intensity);
    if (l.type != LightType::Point) l.direction = r.direction("direction", l.direction);
    if (l.type != LightType::Directional) {
        l.position = r.vec3("position", l.position);
        l.attenuation = r.nonNegative3("attenuation", l.attenuation);
        l.range = float(r.number("range", 0.0));
    }
    if (l.type == LightType::Spot) {
        l.cutoffDeg = float(r.number("cutoff_deg", l.cutoffDeg));
        l.exponent = float(r.number("exponent", l.exponent));
    }
    if (std::optional<LightProblem> p = lightProblem(l)) r.failAt(p->field, p->problem);
    return l;
}

glm::mat4 readTransform(const Reader& r) {
    glm::vec3 translate = r.vec3("translate", glm::vec3(0.0f));
    glm::vec3 rotate = r.vec3("rotate_deg", glm::vec3(0.0f));
    glm::vec3 scale = r.vec3("scale", glm::vec3(1.0f));
    if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f) r.failAt("scale", "must not be zero");
    // Rotations about x, then y, then z (degrees), applied after the scale.
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
    m = glm::rotate(m, glm::radians(rotate.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotate.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotate.x), glm::vec3(1, 0, 0));
    return glm::scale(m, scale);
}

// "mesh": {"positions": [[x,y,z], ...], "normals": [...], "indices": [...]}:
// triangles given in the file. Without indices, each three positions are a
// triangle; without normals, the averaged face normals.
Model readInlineMesh(const Reader& r) {
    r.allowOnly({"positions", "normals", "indices"});
    MeshPart part;
    if (!r.has("positions")) r.fail("missing 'positions'");
    part.positions = r.vec3List("positions");
    if (part.positions.size() > kMaxSceneVertices) r.failAt("positions", "has more vertices than illum takes");
    if (r.has("normals")) {
        part.normals = r.vec3List("normals");
        if (part.normals.size() != part.positions.size())
            r.failAt("normals", "must have one normal per position (" + std::to_string(part.positions.size()) + ")");
        for (size_t i = 0; i < part.normals.size(); ++i) {
            if (!(glm::length(part.normals[i]) > 0.0f))
                r.failAt("normals", "[" + std::to_string(i) + "] must not be a zero vector");
            part.normals[i] = glm::normalize(part.normals[i]);
        }
    }
    if (r.has("indices")) {
        const json& indices = r.raw("indices");
        if (!indices.is_array()) r.failAt("indices", "must be an array of vertex indices");
        for (const json& index : indices) {
            if (!index.is_number_unsigned() || index.get<uint64_t>() >= part.positions.size())
                r.failAt("indices", "must hold whole numbers below the number of positions (" +
                                        std::to_string(part.positions.size()) + ")");
            part.indices.push_back(index.get<uint32_t>());
        }
    } else {
        for (uint32_t i = 0; i < part.positions.size(); ++i) part.indices.push_back(i);
    }
    if (part.indices.empty() || part.indices.size() % 3 != 0)
        r.failAt(r.has("indices") ? "indices" : "positions", "must give whole triangles (a multiple of 3, at least 3)");
    Model model;
    model.parts.push_back(std::move(part));
    return model;
}

Model loadMesh(const std::string& mesh, const std::filesystem::path& sceneDir) {
    if (mesh.rfind("builtin:", 0) == 0) return builtinMesh(mesh);
    std::filesystem::path path(mesh);
    if (path.is_relative()) path = sceneDir / path;
    return loadGltf(path.string());
}

// A scene file's text read and its Scene built, not yet checked.
Scene sceneFromJson(const std::string& text, const std::string& path, const std::string& cameraChoice) {
    checkJsonDepth(path, text.data(), text.size());
    json document;
    try {
        document = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e400
        std::string what = e.what();
        throw Error(path + ": malformed JSON: " + what.substr(what.find(']') + 2));
    }
    Reader root(document, path, "");
    // "$schema" names docs/scene.schema.json for an editor; illum reads nothing from it.
    root.allowOnly({"$schema", "camera", "ambient", "background", "environment", "objects", "lights"});
    if (root.has("$schema")) root.string("$schema");

    Scene scene;
    scene.ambient = root.nonNegative3("ambient", scene.ambient);
    scene.background = root.nonNegative3("background", scene.background);

    std::filesystem::path sceneDir = std::filesystem::path(path).parent_path();
    if (root.has("environment")) {
        // "none", "room", or a .hdr's path relative to the scene file.
        scene.environmentChoice = root.string("environment");
        if (scene.environmentChoice.empty()) root.fail("'environment' must be none, room or a .hdr file's path");
        std::filesystem::path hdr(scene.environmentChoice);
        if (scene.environmentChoice != "none" && scene.environmentChoice != "room" && hdr.is_relative())
            scene.environmentChoice = (sceneDir / hdr).string();
    }
    SceneBuilder builder;
    if (!root.has("objects") || !root.raw("objects").is_array())
        root.fail("'objects' must be an array of objects");
    const json& objects = root.raw("objects");
    for (size_t i = 0; i < objects.size(); ++i) {
        Reader object(objects[i], path, "objects[" + std::to_string(i) + "]");
        object.allowOnly({"mesh", "translate", "rotate_deg", "scale", "material", "double_sided"});
        bool inlineMesh = object.has("mesh") && object.raw("mesh").is_object();
        std::string mesh = inlineMesh ? "triangles" : object.string("mesh");
        std::optional<Material> material;
        if (object.has("material")) material = readMaterial(object.child("material"));
        std::optional<bool> doubleSided = object.boolean("double_sided");
        glm::mat4 transform = readTransform(object);
        Model model;
        if (inlineMesh) {
            model = readInlineMesh(object.child("mesh"));  // its errors name the file and the key
        } else {
            try {
                model = loadMesh(mesh, sceneDir);
            } catch (const Error& e) {
                throw Error(path + ": objects[" + std::to_string(i) + "].mesh: " + e.what());
            }
        }
        model.name = "objects[" + std::to_string(i) + "] (" + mesh + ")";
        try {
            builder.addModel(model, transform, material, doubleSided);
        } catch (const Error& e) {
            throw Error(path + ": objects[" + std::to_string(i) + "]: " + e.what());
        }
    }
    builder.finish(scene);

    std::optional<Camera> chosen;
    try {
        chosen = chosenCamera(cameraChoice, builder.modelCameras(), scene);
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
    if (chosen)
        scene.camera = *chosen;
    else if (root.has("camera"))
        scene.camera = readCamera(root.child("camera"));
    else
        scene.camera = builder.modelCameras().empty() ? fitCamera(scene) : builder.modelCameras().front().camera;

    if (root.has("lights")) {
        if (!root.raw("lights").is_array()) root.fail("'lights' must be an array");
        const json& lights = root.raw("lights");
        for (size_t i = 0; i < lights.size(); ++i)
            scene.lights.push_back(readLight(Reader(lights[i], path, "lights[" + std::to_string(i) + "]")));
    } else {
        scene.lights = builder.modelLights();
        if (scene.lights.empty()) scene.lights.push_back(defaultLight(scene.camera));
    }
    return scene;
}

// A built-in scene, with the camera --camera chooses (a built-in has no
// cameras of its own to choose from, only "fit").
Scene builtinSceneWithCamera(const std::string& argument, const SceneOptions& options) {
    Scene scene = builtinScene(argument);
    try {
        if (std::optional<Camera> chosen = chosenCamera(options.camera, {}, scene)) scene.camera = *chosen;
    } catch (const Error& e) {
        throw Error(argument + ": " + e.what());
    }
    return scene;
}

// A glTF file read into a Model, and its Scene built.
Scene gltfScene(const std::string& argument, const SceneOptions& options) {
    Model model = loadGltf(argument, GltfOptions{options.scene});
    try {
        return sceneFromModel(std::move(model), options.camera);
    } catch (const Error& e) {
        throw Error(argument + ": " + e.what());
    }
}

// A scene file read (at most 64 MiB) and its Scene built.
Scene sceneFileScene(const std::string& argument, const SceneOptions& options) {
    std::vector<unsigned char> bytes = readInputFile(argument, kMaxSceneFileBytes, "scene file larger than 64 MiB");
    return sceneFromJson(std::string(bytes.begin(), bytes.end()), argument, options.camera);
}

// The environment: --environment's, else the scene file's, else room for
// a glTF model and none for the rest (whose images stay as they were); and
// the background --background and --background-blur ask for.
void withEnvironment(Scene& scene, const std::string& argument, const SceneOptions& options) {
    std::string choice = options.environment ? *options.environment
                         : !scene.environmentChoice.empty() ? scene.environmentChoice
                         : scene.source == SceneSource::Model ? "room"
                                                              : "none";
    try {
        PhaseTimer phase("environment " + choice);
        scene.environment = loadEnvironment(choice);
    } catch (const Error& e) {
        // A file --environment names carries its own name; one a scene file names, the scene's too.
        if (options.environment) throw;
        throw Error(argument + ": environment: " + e.what());
    }
    if (options.background) scene.environmentBackground = *options.background == BackgroundChoice::Environment;
    scene.backgroundBlur = float(options.backgroundBlur);
}

}  // namespace

Scene parseSceneJson(const std::string& text, const std::string& path, const std::string& cameraChoice) {
    Scene scene = sceneFromJson(text, path, cameraChoice);
    checkScene(scene, path);
    return scene;
}

// Each kind of input is parsed and built into a Scene, which is then
// checked once, whatever made it.
Scene loadScene(const std::string& argument, const SceneOptions& options) {
    std::string lower = argument;
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    bool builtin = argument.rfind("builtin:", 0) == 0, gltf = endsWith(lower, ".gltf") || endsWith(lower, ".glb");
    if (options.scene && !gltf)
        throw Error(argument + ": --scene " + std::to_string(*options.scene) + ": only a glTF file has scenes to choose");
    Scene scene = builtin ? builtinSceneWithCamera(argument, options)
                  : gltf  ? gltfScene(argument, options)
                          : sceneFileScene(argument, options);
    scene.source = builtin ? SceneSource::Builtin : gltf ? SceneSource::Model : SceneSource::SceneFile;
    checkScene(scene, argument);
    withEnvironment(scene, argument, options);
    return scene;
}

Scene loadSceneForCommand(const std::string& argument, const SceneOptions& options) {
    Scene scene = loadScene(argument, options);
    scene.lights = withShadows(std::move(scene.lights), options.shadows);
    for (const std::string& note : scene.notes) std::fprintf(stderr, "illum: note: %s\n", note.c_str());
    return scene;
}

}  // namespace illum
