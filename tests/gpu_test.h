// Shared set-up for tests that touch Vulkan: one context with the validation
// layer (synchronization validation on) per test suite, and a check after
// every test that the debug messenger reported nothing.
#pragma once

#include <gtest/gtest.h>

#include <memory>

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

}  // namespace illum::test
