#include "gpu_types.h"

#include <cmath>

namespace illum {

std::vector<gpu::Vertex> gpuVertices(const Scene& scene) {
    std::vector<gpu::Vertex> out;
    out.reserve(scene.vertices.size());
    for (const Vertex& v : scene.vertices)
        out.push_back({glm::vec4(v.position, 1.0f), glm::vec4(v.normal, float(v.material)),
                       glm::vec4(v.texcoord, 0.0f, 0.0f)});
    return out;
}

std::vector<gpu::Light> gpuLights(const std::vector<Light>& lights) {
    std::vector<gpu::Light> out;
    out.reserve(lights.size());
    for (const Light& l : lights) {
        float type = l.type == LightType::Point  ? ILLUM_LIGHT_POINT
                     : l.type == LightType::Spot ? ILLUM_LIGHT_SPOT
                                                 : ILLUM_LIGHT_DIRECTIONAL;
        float cosCutoff = float(std::cos(double(l.cutoffDeg) * M_PI / 180.0));
        out.push_back({glm::vec4(l.position, type), glm::vec4(l.direction, cosCutoff),
                       glm::vec4(l.intensity, l.exponent), glm::vec4(l.attenuation, l.range)});
    }
    return out;
}

std::vector<gpu::Material> gpuMaterials(const std::vector<Material>& materials) {
    std::vector<gpu::Material> out;
    out.reserve(materials.size());
    for (const Material& m : materials) {
        auto slot = [](int texture) { return texture < 0 ? ILLUM_NO_TEXTURE : uint32_t(texture); };
        out.push_back({glm::vec4(m.ka, 0.0f), glm::vec4(m.kd, 0.0f), glm::vec4(m.ks, m.ns),
                       glm::vec4(m.emission, 0.0f),
                       glm::uvec4(slot(m.baseColorTexture), slot(m.emissionTexture), 0, 0)});
    }
    return out;
}

GpuTextures gpuTextures(const std::vector<Texture>& textures) {
    GpuTextures out;
    for (const Texture& t : textures) {
        out.infos.push_back({glm::uvec4(uint32_t(out.texels.size()), t.width, t.height, 0)});
        out.texels.insert(out.texels.end(), t.texels.begin(), t.texels.end());
    }
    return out;
}

}  // namespace illum
