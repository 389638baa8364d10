// Shared set-up for tests that touch Vulkan: one context with the validation
// layer (synchronization validation on) per test suite, and a check after
// every test that the debug messenger reported nothing.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "renderer.h"
#include "scene.h"
#include "vulkan_context.h"

namespace illum::test {

// Both G-buffer layouts: the reference tests run each method under each.
inline constexpr GBuffer kGBufferLayouts[] = {GBuffer::Visibility, GBuffer::Attributes};

class GpuTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { context_ = std::make_unique<VulkanContext>(ContextOptions{true, ""}); }
    static void TearDownTestSuite() {
        uint32_t before = validationMessageCount();
        context_.reset();  // the layer reports leaks here
        EXPECT_EQ(validationMessageCount(), before) << "validation messages while destroying the device";
    }
    void SetUp() override { messagesBefore_ = validationMessageCount(); }
    void TearDown() override {
        EXPECT_EQ(validationMessageCount(), messagesBefore_) << "the validation layer reported messages";
    }

    static RenderResult render(const Scene& scene, const RenderSettings& settings) {
        Renderer renderer(*context_, scene);
        return renderer.render(settings, Renderer::Readback::ColourAndTriangleIds);
    }

    static inline std::unique_ptr<VulkanContext> context_;
    uint32_t messagesBefore_ = 0;
};

// A GPU test that runs on each ray path (the parameter): through the BVH
// in compute (any device) and by ray queries, which only a device with
// VK_KHR_ray_query has (Mesa 25's lavapipe); those skip with the reason
// elsewhere. Instantiate with kBothRayPaths and rayPathName.
class RayPathTest : public GpuTest, public ::testing::WithParamInterface<RayPath> {
protected:
    // The suite's context, made again for this test's path where the last test took the other.
    void SetUp() override {
        GpuTest::SetUp();
        const bool queries = GetParam() == RayPath::Query;
        if (queries && !context_->chosenDevice().rayQueriesLack.empty())
            GTEST_SKIP() << context_->chosenDevice().name << " has " << context_->chosenDevice().rayQueriesLack
                         << ": the ray-query path is not tested here (Mesa 25's lavapipe has ray queries)";
        if (context_->rayQueries != queries) {
            const uint32_t before = validationMessageCount();
            context_.reset();
            context_ = std::make_unique<VulkanContext>(ContextOptions{true, "", GetParam()});
            ASSERT_EQ(validationMessageCount(), before) << "validation messages while changing the ray path";
        }
    }
};

inline const auto kBothRayPaths = ::testing::Values(RayPath::Compute, RayPath::Query);
inline std::string rayPathName(const ::testing::TestParamInfo<RayPath>& info) {
    return nameOf(kRayPathNames, info.param);
}

}  // namespace illum::test
