// The BVH's GLSL traversal (shaders/bvh.glsl), which the compute ray path
// casts shadows with, against the CPU's (src/scene/bvh.h, which
// tests/bvh_test.cpp checks against brute force): 10,000 random rays
// through a city and through the shared Duck, their closest hits and
// their any-hit answers, from tests/shaders/trace_rays.comp.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <vector>

#include "builtin_scenes.h"
#include "bvh.h"
#include "bvh_buffers.h"
#include "gpu_barriers.h"
#include "gpu_test.h"
#include "render_pipelines.h"
#include "scene_loader.h"
#include "shader_modules.h"
#include "vk_check.h"

namespace illum::test {
namespace {

struct Ray {
    glm::vec3 origin, direction;
    float tMax, end;  // the closest-hit question's range, and the any-hit one's
};

// The rays: origins in the bounds grown by half, toward random points in
// them, so that most meet something; the any-hit question ends at a random
// fraction of the way.
std::vector<Ray> randomRays(const std::vector<glm::vec3>& positions, size_t count) {
    glm::vec3 lower(1e30f), upper(-1e30f);
    for (const glm::vec3& p : positions) lower = glm::min(lower, p), upper = glm::max(upper, p);
    const glm::vec3 grow = 0.5f * (upper - lower);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    auto in = [&](glm::vec3 a, glm::vec3 b) { return a + (b - a) * glm::vec3(unit(random), unit(random), unit(random)); };
    std::vector<Ray> rays;
    for (size_t i = 0; i < count; ++i) {
        glm::vec3 origin = in(lower - grow, upper + grow), target = in(lower, upper);
        rays.push_back({origin, glm::normalize(target - origin), 1e30f, unit(random) * 2.0f * glm::length(target - origin)});
    }
    return rays;
}

class BvhShader : public GpuTest {
protected:
    // The shader's answers, 2 vec4 a ray (trace_rays.comp).
    std::vector<glm::vec4> trace(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                                 const std::vector<Ray>& rays) {
        const VulkanContext& context = *context_;
        VkDevice device = context.device;
        BvhBuffers bvh(context, positions, indices);
        DescriptorContents views;
        bvh.describe(views);
        std::vector<glm::vec4> packed;
        for (const Ray& r : rays) {
            packed.push_back(glm::vec4(r.origin, r.tMax));
            packed.push_back(glm::vec4(r.direction, r.end));
        }
        Buffer input = uploadBuffer(context, packed, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        Buffer output(context, packed.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Readback);

        const VkDescriptorSetLayoutBinding bindings[] = {
            {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
            {ILLUM_BINDING_BVH_NODES, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
            {ILLUM_BINDING_BVH_TRIANGLES, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
        VkDescriptorSetLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        layoutInfo.bindingCount = 4;
        layoutInfo.pBindings = bindings;
        VkDescriptorSetLayout setLayoutHandle;
        VK_CHECK(vkCreateDescriptorSetLayout(device, &layoutInfo, nullptr, &setLayoutHandle));
        OwnedDescriptorSetLayout setLayout(device, setLayoutHandle);
        const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}, {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 2}};
        VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        poolInfo.maxSets = 1;
        poolInfo.poolSizeCount = 2;
        poolInfo.pPoolSizes = sizes;
        VkDescriptorPool poolHandle;
        VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &poolHandle));
        OwnedDescriptorPool pool(device, poolHandle);
        VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        allocInfo.descriptorPool = pool;
        allocInfo.descriptorSetCount = 1;
        allocInfo.pSetLayouts = setLayout.address();
        VkDescriptorSet set;
        VK_CHECK(vkAllocateDescriptorSets(device, &allocInfo, &set));
        const VkDescriptorBufferInfo buffers[] = {{input.handle(), 0, VK_WHOLE_SIZE}, {output.handle(), 0, VK_WHOLE_SIZE}};
        VkWriteDescriptorSet writes[4]{};
        for (uint32_t b = 0; b < 4; ++b) {
            writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set, bindings[b].binding, 0, 1,
                         bindings[b].descriptorType};
            if (b < 2) writes[b].pBufferInfo = &buffers[b];
            else writes[b].pTexelBufferView = &views.texelViews[bindings[b].binding];
        }
        vkUpdateDescriptorSets(device, 4, writes, 0, nullptr);

        VkPushConstantRange count{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(uint32_t)};
        VkPipelineLayoutCreateInfo pipelineLayoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        pipelineLayoutInfo.setLayoutCount = 1;
        pipelineLayoutInfo.pSetLayouts = setLayout.address();
        pipelineLayoutInfo.pushConstantRangeCount = 1;
        pipelineLayoutInfo.pPushConstantRanges = &count;
        VkPipelineLayout pipelineLayoutHandle;
        VK_CHECK(vkCreatePipelineLayout(device, &pipelineLayoutInfo, nullptr, &pipelineLayoutHandle));
        OwnedPipelineLayout pipelineLayout(device, pipelineLayoutHandle);

        OwnedShaderModule module = loadShaderModuleFile(device, ILLUM_TEST_SHADER_DIR "/trace_rays.comp.spv");
        VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT,
                              module, "main", nullptr};
        pipelineInfo.layout = pipelineLayout;
        VkPipeline pipelineHandle;
        VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipelineHandle));
        OwnedPipeline pipeline(device, pipelineHandle);

        const uint32_t rayCount = uint32_t(rays.size());
        context.submitAndWait([&](VkCommandBuffer cmd) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout, 0, 1, &set, 0, nullptr);
            vkCmdPushConstants(cmd, pipelineLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(rayCount), &rayCount);
            vkCmdDispatch(cmd, (rayCount + 63) / 64, 1, 1);
            memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                          VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        });
        std::vector<glm::vec4> hits(packed.size());
        std::memcpy(hits.data(), output.mapped(), hits.size() * sizeof(glm::vec4));
        return hits;
    }

    // Each ray's GPU answers against the CPU traversal's. Where the two
    // closest hits name different triangles they must be at the same
    // distance (a ray through a shared edge or vertex, where either triangle
    // is right); the any-hit answers may differ only where the question
    // ends within rounding of a hit.
    void expectSameAnswers(const Scene& scene, size_t count) {
        std::vector<glm::vec3> positions;
        for (const Vertex& v : scene.vertices) positions.push_back(v.position);
        const std::vector<Ray> rays = randomRays(positions, count);
        const std::vector<glm::vec4> gpu = trace(positions, scene.indices, rays);
        const Bvh bvh = buildBvh(positions, scene.indices);
        size_t hitCount = 0, blocked = 0, otherTriangle = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
            const Ray& r = rays[i];
            std::optional<RayHit> cpu = closestHit(bvh, positions, scene.indices, r.origin, r.direction, 0.0f, r.tMax);
            const glm::vec4 hit = gpu[2 * i];
            ASSERT_EQ(cpu.has_value(), hit.x >= 0.0f) << "ray " << i;
            const bool cpuBlocked = anyHit(bvh, positions, scene.indices, r.origin, r.direction, 0.0f, r.end);
            if (cpu) {
                ++hitCount;
                EXPECT_NEAR(hit.x, cpu->t, 1e-5f * std::max(1.0f, cpu->t)) << "ray " << i;
                uint32_t triangle;
                std::memcpy(&triangle, &hit.y, sizeof(triangle));
                if (triangle == cpu->triangle) {
                    EXPECT_NEAR(hit.z, cpu->barycentrics.x, 1e-4f) << "ray " << i;
                    EXPECT_NEAR(hit.w, cpu->barycentrics.y, 1e-4f) << "ray " << i;
                } else {
                    ++otherTriangle;
                }
                if (std::abs(cpu->t - r.end) < 1e-4f * std::max(1.0f, cpu->t)) continue;
            }
            blocked += cpuBlocked;
            EXPECT_EQ(gpu[2 * i + 1].x == 1.0f, cpuBlocked) << "ray " << i;
        }
        EXPECT_GT(hitCount, count / 4);  // the rays meet the scene
        EXPECT_GT(blocked, count / 10);
        EXPECT_LE(otherTriangle, count / 1000);
    }
};

TEST_F(BvhShader, ClosestAndAnyHitsEqualTheCpuTraversalOnACity) {
    expectSameAnswers(loadScene("builtin:city?blocks=3&detail=6"), 10000);
}

TEST_F(BvhShader, ClosestAndAnyHitsEqualTheCpuTraversalOnASharedModel) {
    const std::string model = ILLUM_SHARED_DIR "/gltf/Duck/glTF/Duck.gltf";
    if (!std::filesystem::exists(model)) GTEST_SKIP() << model << " is not there (../shared beside the checkout)";
    expectSameAnswers(loadScene(model), 10000);
}

}  // namespace
}  // namespace illum::test
