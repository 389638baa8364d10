#include "shadow_tracer.h"

#include <algorithm>
#include <cmath>

#include "shared_types.h"

namespace illum::reference {

double sceneDiagonal(const Scene& scene) {
    return std::max(glm::length(glm::dvec3(scene.bounds.max - scene.bounds.min)), 1e-6);
}

double rayOffset(const Scene& scene) { return ILLUM_SHADOW_RAY_OFFSET * sceneDiagonal(scene); }

namespace {

// Where the ray (origin, unit direction) meets the plane of `triangle` with
// t in (0, tMax) (Moeller-Trumbore): false where it does not, else `t` and
// the barycentrics, not clamped, and the least of them (< 0: outside).
bool planeHit(const Scene& scene, uint32_t triangle, const glm::dvec3& origin, const glm::dvec3& direction,
              double tMax, double& t, glm::dvec3& b, double& inside) {
    const uint32_t* idx = cornersOf(scene, triangle);
    glm::dvec3 p0 = position(scene, idx[0]), e1 = position(scene, idx[1]) - p0, e2 = position(scene, idx[2]) - p0;
    glm::dvec3 p = glm::cross(direction, e2);
    double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-300) return false;
    glm::dvec3 s = origin - p0, q = glm::cross(s, e1);
    double u = glm::dot(s, p) / det, v = glm::dot(direction, q) / det;
    t = glm::dot(e2, q) / det;
    if (!(t > 0.0 && t < tMax)) return false;
    b = glm::dvec3(1.0 - u - v, u, v);
    inside = std::min({b.x, b.y, b.z});
    return true;
}

}  // namespace

double ShadowTracer::alphaStops(uint32_t t, const glm::dvec3& b) const {
    const uint32_t* idx = cornersOf(scene, t);
    const Material& m = materialOf(scene, t);
    if (m.alphaMode == AlphaMode::Opaque) return INFINITY;
    Texcoords uv{};
    double vertexAlpha = 0.0;
    for (int k = 0; k < 3; ++k) {
        const Vertex& v = scene.vertices[idx[k]];
        uv.at[0] += b[k] * glm::dvec2(v.texcoord);
        uv.at[1] += b[k] * glm::dvec2(v.texcoord1);
        vertexAlpha += b[k] * v.colour.a;
    }
    double alpha = m.alpha * vertexAlpha * sampleSlot(chains, m.baseColorTexture, uv, true).a;
    return alpha - (m.alphaMode == AlphaMode::Mask ? m.alphaCutoff : 0.5);
}

bool ShadowTracer::visible(const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& L, double d) {
    double offset = rayOffset(scene);
    double end = d < 0.0 ? 2.0 * sceneDiagonal(scene) : d - offset;
    if (end <= 0.0) return true;
    glm::dvec3 origin = P + lift + N * offset;
    // A hit inside a triangle (in double precision) stops the ray; one
    // within the margins is a hit or a miss that float may see otherwise.
    bool sureHit = false, hit = false, close = false;
    for (uint32_t t = 0; t < scene.triangleCount(); ++t) {
        double along, inside;
        glm::dvec3 b;
        if (!planeHit(scene, t, origin, L, end, along, b, inside) || inside < -kEdgeMargin) continue;
        double stops = alphaStops(t, b);
        bool sure = inside > kEdgeMargin && std::abs(stops) > kAlphaMargin;
        if (inside >= 0.0 && stops >= 0.0) {
            hit = true;
            sureHit |= sure;
        } else if (!sure) {
            close = true;
        }
        if (sureHit) return false;
    }
    nearEdge |= hit || close;
    return !hit;
}

NearestHit nearestHit(const Scene& scene, const glm::dvec3& origin, const glm::dvec3& direction, double tMax) {
    NearestHit nearest;
    // The nearest hit inside a triangle, and the nearest plane met within
    // the margin outside one's edges: float may take that one instead.
    double closeT = INFINITY;
    for (uint32_t t = 0; t < scene.triangleCount(); ++t) {
        double along, inside;
        glm::dvec3 b;
        if (!planeHit(scene, t, origin, direction, tMax, along, b, inside) || inside < -kEdgeMargin) continue;
        if (inside < kEdgeMargin) closeT = std::min(closeT, along);
        if (inside < 0.0 || (nearest.found && along >= nearest.t)) continue;
        nearest.found = true;
        nearest.triangle = t;
        nearest.t = along;
        nearest.barycentrics = b;
    }
    // A triangle met near its edge no farther than the hit (the hit's own, or a neighbour's).
    const double tolerance = 1e-6 * std::max(1.0, tMax);
    nearest.nearEdge = closeT <= (nearest.found ? nearest.t + tolerance : tMax);
    return nearest;
}

}  // namespace illum::reference
