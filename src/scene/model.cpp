#include "model.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace illum {

void transformPart(MeshPart& part, const glm::mat4& transform) {
    glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(transform)));
    for (glm::vec3& p : part.positions) p = glm::vec3(transform * glm::vec4(p, 1.0f));
    for (glm::vec3& n : part.normals) n = glm::normalize(normalMatrix * n);
    bool mirrored = glm::determinant(glm::mat3(transform)) < 0.0f;
    for (glm::vec4& t : part.tangents) {
        glm::vec3 direction = glm::mat3(transform) * glm::vec3(t);
        float length = glm::length(direction);
        t = glm::vec4(length > 0.0f ? direction / length : glm::vec3(t), mirrored ? -t.w : t.w);
    }
    if (mirrored)
        for (size_t i = 0; i + 2 < part.indices.size(); i += 3)
            std::swap(part.indices[i + 1], part.indices[i + 2]);
}

std::vector<glm::vec3> averagedFaceNormals(const std::vector<glm::vec3>& positions,
                                           const std::vector<uint32_t>& indices) {
    std::vector<glm::vec3> sums(positions.size(), glm::vec3(0.0f));
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        const glm::vec3& a = positions[indices[i]];
        glm::vec3 n = glm::cross(positions[indices[i + 1]] - a, positions[indices[i + 2]] - a);
        float length = glm::length(n);
        if (!(length > 0.0f)) continue;  // a degenerate face has no normal to give
        for (int k = 0; k < 3; ++k) sums[indices[i + k]] += n / length;
    }
    for (glm::vec3& n : sums) {
        float length = glm::length(n);
        n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return sums;
}

std::vector<glm::vec4> generatedTangents(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                         const std::vector<glm::vec2>& texcoords, const std::vector<uint32_t>& indices) {
    std::vector<glm::vec3> uSums(positions.size(), glm::vec3(0.0f)), vSums(positions.size(), glm::vec3(0.0f));
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        const uint32_t* f = &indices[i];
        glm::vec3 e1 = positions[f[1]] - positions[f[0]], e2 = positions[f[2]] - positions[f[0]];
        // v negated: glTF's texture space has +v down, its normal maps +y up.
        glm::vec2 d1 = texcoords[f[1]] - texcoords[f[0]], d2 = texcoords[f[2]] - texcoords[f[0]];
        d1.y = -d1.y;
        d2.y = -d2.y;
        float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-20f)) continue;  // no texture-space direction on this face
        glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det, dPdv = (e2 * d1.x - e1 * d2.x) / det;
        for (int k = 0; k < 3; ++k) {
            glm::vec3 a = positions[f[(k + 1) % 3]] - positions[f[k]], b = positions[f[(k + 2) % 3]] - positions[f[k]];
            float la = glm::length(a), lb = glm::length(b);
            if (!(la > 0.0f && lb > 0.0f)) continue;
            float angle = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
            uSums[f[k]] += angle * dPdu;
            vSums[f[k]] += angle * dPdv;
        }
    }
    std::vector<glm::vec4> tangents(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        const glm::vec3& n = normals[i];
        glm::vec3 t = uSums[i] - n * glm::dot(n, uSums[i]);
        if (!(glm::length(t) > 1e-12f)) {  // no u direction here: any perpendicular will do
            glm::vec3 other = std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
            t = glm::cross(other, n);
        }
        t = glm::normalize(t);
        tangents[i] = glm::vec4(t, glm::dot(glm::cross(n, t), vSums[i]) < 0.0f ? -1.0f : 1.0f);
    }
    return tangents;
}

Light transformLight(Light light, const glm::mat4& transform) {
    light.position = glm::vec3(transform * glm::vec4(light.position, 1.0f));
    glm::vec3 direction = glm::mat3(transform) * light.direction;
    if (glm::length(direction) > 0.0f) light.direction = glm::normalize(direction);
    return light;
}

Camera transformCamera(Camera camera, const glm::mat4& transform) {
    glm::vec3 forward = glm::mat3(transform) * (camera.target - camera.eye);
    glm::vec3 up = glm::mat3(transform) * camera.up;
    camera.eye = glm::vec3(transform * glm::vec4(camera.eye, 1.0f));
    camera.target = camera.eye + forward;
    camera.up = glm::normalize(up);
    return camera;
}

}  // namespace illum
