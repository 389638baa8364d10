#include "scene_checks.h"

#include <cmath>

#include "errors.h"

namespace illum {
namespace {

bool finite(const glm::vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool nonNegative(const glm::vec3& v) { return finite(v) && v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f; }
// Zero, or so small or large that normalising it gives no unit vector.
bool usableDirection(const glm::vec3& v) {
    if (!finite(v)) return false;
    float length = glm::length(v);
    return std::isfinite(length) && length > 1e-30f;
}

}  // namespace

std::optional<LightProblem> lightProblem(const Light& l) {
    if (!nonNegative(l.intensity)) return LightProblem{"intensity", "must be finite and >= 0"};
    if (l.type != LightType::Directional && !finite(l.position)) return LightProblem{"position", "must be finite"};
    if (l.type != LightType::Point && !usableDirection(l.direction))
        return LightProblem{"direction", "must be a finite, non-zero vector"};
    if (l.type == LightType::Spot) {
        if (!(l.cutoffDeg > 0.0f && l.cutoffDeg <= 90.0f)) return LightProblem{"cutoff_deg", "must be in (0, 90]"};
        if (!(l.exponent >= 0.0f) || !std::isfinite(l.exponent)) return LightProblem{"exponent", "must be >= 0"};
    }
    if (l.type != LightType::Directional) {
        if (!nonNegative(l.attenuation)) return LightProblem{"attenuation", "must be finite and >= 0"};
        if (!(l.attenuation.x > 0.0f || l.attenuation.y > 0.0f || l.attenuation.z > 0.0f))
            return LightProblem{"attenuation", "must not be all zero"};
        if (!(l.range >= 0.0f) || !std::isfinite(l.range)) return LightProblem{"range", "must be finite and >= 0"};
    }
    return std::nullopt;
}

namespace {

class Checker {
public:
    explicit Checker(const std::string& source) : source_(source) {}
    [[noreturn]] void fail(const std::string& what, const std::string& problem) const {
        throw Error(source_ + ": " + what + ": " + problem);
    }

    void camera(const Camera& c) const {
        if (!finite(c.eye) || !finite(c.target)) fail("camera", "eye and target must be finite");
        if (!usableDirection(c.target - c.eye)) fail("camera", "eye and target must differ");
        if (!usableDirection(c.up)) fail("camera", "up must not be a zero vector");
        if (!usableDirection(glm::cross(glm::normalize(c.target - c.eye), glm::normalize(c.up))))
            fail("camera", "up must not be parallel to the view direction");
        if (!(c.fovYDeg > 0.0f && c.fovYDeg < 180.0f)) fail("camera", "fov_y_deg must be in (0, 180)");
        if (!(c.orthoHeight >= 0.0f) || !std::isfinite(c.orthoHeight)) fail("camera", "ortho_height must be > 0");
        if (!(c.nearPlane > 0.0f) || !std::isfinite(c.nearPlane)) fail("camera", "near must be > 0");
        if (!(c.farPlane > c.nearPlane) || !std::isfinite(c.farPlane)) fail("camera", "far must be greater than near");
    }

    void light(const Light& l, size_t index) const {
        if (std::optional<LightProblem> p = lightProblem(l))
            fail("light " + std::to_string(index), std::string(p->field) + " " + p->problem);
    }

    void material(const Material& m, size_t index, size_t textures) const {
        std::string what = "material " + std::to_string(index);
        if (!nonNegative(m.ka) || !nonNegative(m.kd) || !nonNegative(m.ks) || !nonNegative(m.emission))
            fail(what, "ka, kd, ks and emission must be finite and >= 0");
        if (!(m.ns >= 0.0f) || !std::isfinite(m.ns)) fail(what, "ns must be finite and >= 0");
        if (!nonNegative(m.baseColor)) fail(what, "the base colour must be finite and >= 0");
        auto unit = [](float v) { return v >= 0.0f && v <= 1.0f; };
        if (!unit(m.metallic) || !unit(m.roughness) || !unit(m.occlusionStrength) || !unit(m.alpha))
            fail(what, "metallic, roughness, occlusion strength and alpha must be in [0, 1]");
        if (!(m.alphaCutoff >= 0.0f) || !std::isfinite(m.alphaCutoff)) fail(what, "the alpha cutoff must be finite and >= 0");
        if (!std::isfinite(m.normalScale)) fail(what, "the normal scale must be finite");
        for (const TextureSlot* slot : textureSlots(m)) {
            if (slot->index < -1 || (slot->index >= 0 && size_t(slot->index) >= textures))
                fail(what, "texture " + std::to_string(slot->index) + " does not exist");
            if (slot->texCoord != 0 && slot->texCoord != 1) fail(what, "a texture reads TEXCOORD_0 or TEXCOORD_1 only");
            for (int c = 0; c < 3; ++c)
                if (!finite(slot->transform[c])) fail(what, "a texture transform is not finite");
        }
    }

    void texture(const Texture& t, size_t index) const {
        std::string what = "texture " + std::to_string(index);
        if (t.width == 0 || t.height == 0 || t.width > kMaxTextureSide || t.height > kMaxTextureSide)
            fail(what, std::to_string(t.width) + " x " + std::to_string(t.height) + " is outside 1 to " +
                           std::to_string(kMaxTextureSide) + " per side");
        if (t.texels.size() != uint64_t(t.width) * t.height) fail(what, "texel count does not match its size");
    }

    void geometry(const Scene& scene) const {
        if (scene.vertices.size() > kMaxSceneVertices)
            fail("geometry", std::to_string(scene.vertices.size()) + " vertices, over the limit of " +
                                 std::to_string(kMaxSceneVertices));
        if (scene.indices.size() % 3 || scene.triangleCount() > kMaxSceneTriangles)
            fail("geometry", "the triangle list is not whole triangles or over the limit of " +
                                 std::to_string(kMaxSceneTriangles));
        for (size_t i = 0; i < scene.vertices.size(); ++i) {
            const Vertex& v = scene.vertices[i];
            if (!finite(v.position)) fail("vertex " + std::to_string(i), "position is not finite (after its object's transform)");
            if (!usableDirection(v.normal)) fail("vertex " + std::to_string(i), "normal is zero or not finite (after its object's transform)");
            if (!finite(v.texcoord) || !finite(v.texcoord1))
                fail("vertex " + std::to_string(i), "texture coordinate is not finite");
            if (!nonNegative(glm::vec3(v.colour)) || !(v.colour.a >= 0.0f && v.colour.a <= 1.0f))
                fail("vertex " + std::to_string(i), "colour is not finite and >= 0, or its alpha not in [0, 1]");
            if (!usableDirection(glm::vec3(v.tangent)) || !(std::abs(v.tangent.w) == 1.0f))
                fail("vertex " + std::to_string(i), "tangent is zero or not finite, or its w is not 1 or -1");
            if (v.material >= scene.materials.size()) fail("vertex " + std::to_string(i), "material does not exist");
        }
        for (size_t i = 0; i < scene.indices.size(); ++i)
            if (scene.indices[i] >= scene.vertices.size())
                fail("index " + std::to_string(i), "past the vertex count " + std::to_string(scene.vertices.size()));
        for (uint32_t v : scene.points)
            if (v >= scene.vertices.size()) fail("point " + std::to_string(v), "past the vertex count");
        for (uint32_t v : scene.lines)
            if (uint64_t(v) + 1 >= scene.vertices.size()) fail("line from vertex " + std::to_string(v), "past the vertex count");
    }

private:
    const std::string& source_;
};

}  // namespace

void checkScene(const Scene& scene, const std::string& source) {
    Checker check(source);
    // Geometry first: a camera fitted to broken geometry is broken too, and
    // the geometry is the cause to report.
    if (scene.materials.empty()) check.fail("materials", "a scene needs at least one");
    check.geometry(scene);
    for (size_t i = 0; i < scene.materials.size(); ++i) check.material(scene.materials[i], i, scene.textures.size());
    for (size_t i = 0; i < scene.textures.size(); ++i) check.texture(scene.textures[i], i);
    for (size_t i = 0; i < scene.lights.size(); ++i) check.light(scene.lights[i], i);
    if (!nonNegative(scene.ambient)) check.fail("ambient", "must be finite and >= 0");
    if (!nonNegative(scene.background)) check.fail("background", "must be finite and >= 0");
    check.camera(scene.camera);
}

}  // namespace illum
