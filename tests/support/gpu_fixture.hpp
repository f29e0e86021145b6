#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "app/camera.hpp"
#include "render/frame_input.hpp"
#include "render/offscreen_target.hpp"
#include "vk/context.hpp"

namespace shadelab {
class HeadlessRenderer;
}

namespace shadelab::testing {

// Every GPU test renders with the validation layer and synchronization validation on, and
// fails if the layer reports anything, including at device destruction. The device is
// the best fitting one (lavapipe on a machine without a GPU); SHADELAB_TEST_DEVICE picks
// another, as --device does.
class GpuTest : public ::testing::Test {
  protected:
    void SetUp() override;
    void TearDown() override;

    // Destroys the context now (and checks validation then); tests call it when they must
    // see messages of teardown inside the test body.
    void destroyContext();

    const vk::Context& context() const { return *context_; }
    const vk::ValidationLog& validationLog() const { return *log_; }

  private:
    std::uint64_t fallbacksAtStart_ = 0;
    std::shared_ptr<vk::ValidationLog> log_;
    std::unique_ptr<vk::Context> context_;
};

// Keeps the Vulkan driver loaded for the whole test program (see gpu_fixture.cpp); every GPU
// test that makes its own Context calls it first.
void keepDriverLoaded();

// The render path the tests' frames ask for: SHADELAB_TEST_PATH=deferred (or forward, the
// default). CTest runs the reference, view and split-view suites once per path
// (tests/CMakeLists.txt); under deferred, a test whose frames fall back to the forward path
// (Renderer::deferredFallbacks) fails.
RenderPath testRenderPath();
// Where deferred test frames shade: Compute under SHADELAB_TEST_PATH=deferred (on every device,
// CPU ones included, where Auto would pick the fragment stage), Fragment under
// deferred-fragment (the G-buffer and a fullscreen draw, where the frame allows it).
DeferredShading testDeferredShading();

// A camera looking from `eye` at `target` with a vertical field of view in degrees.
FlyCamera makeCamera(const glm::vec3& eye, const glm::vec3& target, float fovDegrees = 40.0f);

FrameInput makeInput(const FlyCamera& camera, float aspect, const std::vector<PointLight>& lights,
                     ShadingConfig shading, glm::vec3 ambient = glm::vec3(0.0f));

// A pixel covered by geometry: the position and normal views' values there and the final
// image's radiance, what a per-pixel reference is computed from.
struct ShadedPixel {
    std::uint32_t x = 0;
    std::uint32_t y = 0;
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0};  // normalised
    glm::dvec3 radiance{0.0};
};

// Renders `input` in the position, normal and final views (its own view is ignored) and
// returns the covered pixels, row by row.
std::vector<ShadedPixel> shadedPixels(HeadlessRenderer& renderer, FrameInput input);

// Linear RGBA of pixel (x, y), top row first.
glm::vec4 linearAt(const FrameImages& images, std::uint32_t x, std::uint32_t y);

// True where the scene pass drew geometry (alpha 1; the clear colour has alpha 0).
bool covered(const FrameImages& images, std::uint32_t x, std::uint32_t y);

}  // namespace shadelab::testing
