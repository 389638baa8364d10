#include "builtin_meshes.h"

#include <charconv>
#include <cmath>
#include <map>
#include <numbers>

#include "errors.h"

namespace illum {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr int kMaxSubdivision = 4096;

// A (rows + 1) x (columns + 1) vertex grid, two triangles per cell.
void gridIndices(MeshPart& part, int columns, int rows) {
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) {
            uint32_t a = r * (columns + 1) + c, b = a + 1, d = a + (columns + 1), e = d + 1;
            part.indices.insert(part.indices.end(), {a, d, b, b, d, e});
        }
}

}  // namespace

MeshPart makeSphere(int segments, int rings) {
    MeshPart part;
    for (int r = 0; r <= rings; ++r) {
        float theta = kPi * r / rings;  // from the north pole
        for (int s = 0; s <= segments; ++s) {
            float phi = 2.0f * kPi * s / segments;
            glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            part.positions.push_back(n);
            part.normals.push_back(n);
            part.texcoords.emplace_back(float(s) / segments, float(r) / rings);
        }
    }
    gridIndices(part, segments, rings);
    return part;
}

MeshPart makePlane(int subdivisions) {
    MeshPart part;
    for (int r = 0; r <= subdivisions; ++r)
        for (int c = 0; c <= subdivisions; ++c) {
            float u = float(c) / subdivisions, v = float(r) / subdivisions;
            part.positions.emplace_back(-1.0f + 2.0f * u, 0.0f, -1.0f + 2.0f * v);
            part.normals.emplace_back(0.0f, 1.0f, 0.0f);
            part.texcoords.emplace_back(u, v);
        }
    gridIndices(part, subdivisions, subdivisions);
    return part;
}

MeshPart makeCube() {
    MeshPart part;
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        // Two axes spanning the face, ordered so that u x v = n.
        glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        glm::vec3 v = glm::cross(n, u);
        uint32_t base = uint32_t(part.positions.size());
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            part.positions.push_back(n + c[0] * u + c[1] * v);
            part.normals.push_back(n);
            part.texcoords.emplace_back((c[0] + 1) * 0.5f, (c[1] + 1) * 0.5f);
        }
        // Counter-clockwise seen from outside: u x v = u x (n x u) = n.
        part.indices.insert(part.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return part;
}

MeshPart makeTorus(int segments, int sides) {
    constexpr float major = 1.0f, minor = 0.35f;
    MeshPart part;
    for (int s = 0; s <= segments; ++s) {
        float phi = 2.0f * kPi * s / segments;
        glm::vec3 ring(std::cos(phi), 0.0f, -std::sin(phi));
        for (int t = 0; t <= sides; ++t) {
            float theta = 2.0f * kPi * t / sides;
            glm::vec3 n = std::cos(theta) * ring + std::sin(theta) * glm::vec3(0, 1, 0);
            part.positions.push_back(major * ring + minor * n);
            part.normals.push_back(n);
            part.texcoords.emplace_back(float(s) / segments, float(t) / sides);
        }
    }
    gridIndices(part, sides, segments);
    return part;
}

BuiltinSpec::BuiltinSpec(const std::string& spec) : spec_(spec) {
    std::string body = spec.substr(std::string("builtin:").size());
    name = body.substr(0, body.find('?'));
    size_t q = body.find('?');
    if (q == std::string::npos) return;
    std::string query = body.substr(q + 1);
    size_t start = 0;
    while (start <= query.size()) {
        size_t end = query.find('&', start);
        std::string pair = query.substr(start, end == std::string::npos ? std::string::npos : end - start);
        size_t eq = pair.find('=');
        if (eq == std::string::npos) throw Error(spec + ": parameter '" + pair + "' has no value");
        std::string key = pair.substr(0, eq), value = pair.substr(eq + 1);
        int number = 0;
        auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), number);
        if (ec != std::errc() || ptr != value.data() + value.size())
            throw Error(spec + ": parameter '" + key + "' is not an integer: '" + value + "'");
        params_[key] = number;
        if (end == std::string::npos) break;
        start = end + 1;
    }
}

int BuiltinSpec::take(const char* key, int fallback, int minimum, int maximum) {
    auto it = params_.find(key);
    if (it == params_.end()) return fallback;
    int value = it->second;
    params_.erase(it);
    if (value < minimum || value > maximum)
        throw Error(spec_ + ": " + key + " must be in [" + std::to_string(minimum) + ", " + std::to_string(maximum) +
                    "], got " + std::to_string(value));
    return value;
}

void BuiltinSpec::limitTriangles(uint64_t triangles) const {
    if (triangles > kMaxBuiltinTriangles)
        throw Error(spec_ + ": would make " + std::to_string(triangles) + " triangles, over the limit of " +
                    std::to_string(kMaxBuiltinTriangles) + " for a built-in");
}

void BuiltinSpec::finish() const {
    if (!params_.empty()) throw Error(spec_ + ": unknown parameter '" + params_.begin()->first + "' for builtin:" + name);
}

Model builtinMesh(const std::string& spec) {
    BuiltinSpec parsed(spec);
    const std::string& name = parsed.name;
    auto take = [&](const char* key, int fallback, int minimum) {
        return parsed.take(key, fallback, minimum, kMaxSubdivision);
    };
    // Every parameter is checked before anything is built.
    Model model;
    model.name = spec;
    if (name == "sphere") {
        int segments = take("segments", 32, 3), rings = take("rings", 16, 2);
        parsed.limitTriangles(2ull * segments * rings);
        parsed.finish();
        model.parts.push_back(makeSphere(segments, rings));
    } else if (name == "plane") {
        int subdivisions = take("subdivisions", 1, 1);
        parsed.limitTriangles(2ull * subdivisions * subdivisions);
        parsed.finish();
        model.parts.push_back(makePlane(subdivisions));
    } else if (name == "cube") {
        parsed.finish();
        model.parts.push_back(makeCube());
    } else if (name == "torus") {
        int segments = take("segments", 48, 3), sides = take("sides", 24, 3);
        parsed.limitTriangles(2ull * segments * sides);
        parsed.finish();
        model.parts.push_back(makeTorus(segments, sides));
    } else {
        throw Error(spec + ": unknown built-in mesh '" + name + "' (sphere, plane, cube, torus)");
    }
    return model;
}

}  // namespace illum
