// Steady-state frames do no heap allocation, write no descriptors and create no pipelines:
// the frame loop only records commands and writes the per-frame buffers, on either render path
// (CTest runs this file deferred too). Counted by
// replacing the global allocation functions of this test program and wrapping volk's
// function pointers.
//
// This is the one GPU test without the validation layer: the layer is C++ inside this
// process and allocates on almost every Vulkan call, which would bury the count of our own
// allocations. The same frames run under validation in every other GPU test.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

#include "app/session.hpp"
#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "render/msaa.hpp"
#include "shared/gpu_types.h"

namespace {

std::atomic<bool> countAllocations{false};
std::atomic<int> allocations{0};
// Only the test's own thread, which records every frame, is counted: a driver's worker
// threads are not ours (lavapipe's compile LLVM code as it executes compute work).
thread_local bool recordingThread = false;

}  // namespace

// AddressSanitizer replaces the allocation functions itself; replacing them again would mix
// its bookkeeping with ours. Under it, allocations are not counted (the release build does).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCountingAllocations = false;
#else
constexpr bool kCountingAllocations = true;

namespace {

void* allocate(std::size_t size) {
    if (recordingThread && countAllocations.load(std::memory_order_relaxed)) {
        allocations.fetch_add(1, std::memory_order_relaxed);
    }
    if (void* p = std::malloc(size == 0 ? 1 : size)) {
        return p;
    }
    throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) {
    return allocate(size);
}
void* operator new[](std::size_t size) {
    return allocate(size);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
#endif

namespace shadelab::testing {
namespace {

std::atomic<int> descriptorWrites{0};
std::atomic<int> pipelinesCreated{0};
PFN_vkUpdateDescriptorSets realUpdateDescriptorSets = nullptr;
PFN_vkCreateGraphicsPipelines realCreateGraphicsPipelines = nullptr;
PFN_vkCreateComputePipelines realCreateComputePipelines = nullptr;

VKAPI_ATTR void VKAPI_CALL countingUpdateDescriptorSets(VkDevice device, uint32_t writeCount,
                                                        const VkWriteDescriptorSet* writes,
                                                        uint32_t copyCount,
                                                        const VkCopyDescriptorSet* copies) {
    descriptorWrites += int(writeCount + copyCount);
    realUpdateDescriptorSets(device, writeCount, writes, copyCount, copies);
}

VKAPI_ATTR VkResult VKAPI_CALL
countingCreateGraphicsPipelines(VkDevice device, VkPipelineCache cache, uint32_t count,
                                const VkGraphicsPipelineCreateInfo* infos,
                                const VkAllocationCallbacks* allocator, VkPipeline* pipelines) {
    pipelinesCreated += int(count);
    return realCreateGraphicsPipelines(device, cache, count, infos, allocator, pipelines);
}

VKAPI_ATTR VkResult VKAPI_CALL
countingCreateComputePipelines(VkDevice device, VkPipelineCache cache, uint32_t count,
                               const VkComputePipelineCreateInfo* infos,
                               const VkAllocationCallbacks* allocator, VkPipeline* pipelines) {
    pipelinesCreated += int(count);
    return realCreateComputePipelines(device, cache, count, infos, allocator, pipelines);
}

class SteadyState : public ::testing::Test {
  protected:
    void SetUp() override {
        keepDriverLoaded();
        vk::ContextOptions options;
        if (const char* device = std::getenv("SHADELAB_TEST_DEVICE")) {
            options.deviceSelector = device;
        }
        context_ = std::make_unique<vk::Context>(options);
        realUpdateDescriptorSets = vkUpdateDescriptorSets;
        realCreateGraphicsPipelines = vkCreateGraphicsPipelines;
        realCreateComputePipelines = vkCreateComputePipelines;
        vkUpdateDescriptorSets = countingUpdateDescriptorSets;
        vkCreateGraphicsPipelines = countingCreateGraphicsPipelines;
        vkCreateComputePipelines = countingCreateComputePipelines;
        recordingThread = true;
    }
    void TearDown() override {
        recordingThread = false;
        vkUpdateDescriptorSets = realUpdateDescriptorSets;
        vkCreateGraphicsPipelines = realCreateGraphicsPipelines;
        vkCreateComputePipelines = realCreateComputePipelines;
        context_.reset();
    }
    const vk::Context& context() const { return *context_; }

  private:
    std::unique_ptr<vk::Context> context_;
};

// Renders warm-up frames, then counts what 100 frames allocate, write and create.
// `cycleDisplay`: change tone mapper and exposure every frame, as the panel's slider does,
// which must not create pipelines either.
struct SteadyCounts {
    int allocations = -1;
    int writes = -1;
    int pipelines = -1;
};

SteadyCounts countSteadyFrames(HeadlessRenderer& renderer, Session& session, bool cycleDisplay) {
    constexpr int kWarmup = 10;
    constexpr int kMeasured = 100;
    int countedAllocations = -1;
    int countedWrites = -1;
    int countedPipelines = -1;
    renderer.render(
        [&](int frame) {
            if (frame == kWarmup) {
                allocations = 0;
                descriptorWrites = 0;
                pipelinesCreated = 0;
                countAllocations = true;
            }
            if (frame == kWarmup + kMeasured) {
                countAllocations = false;
                countedAllocations = allocations;
                countedWrites = descriptorWrites;
                countedPipelines = pipelinesCreated;
            }
            session.advance(1.0 / 60.0);  // the animation runs, as in the viewer
            if (cycleDisplay) {
                session.display().toneMapper = ToneMapper(std::uint32_t(frame) % 4);
                session.display().exposure = 0.25f * float(frame % 9) - 1.0f;
            }
            return session.frameInput(1.5f);
        },
        kWarmup + kMeasured + 1);
    return {countedAllocations, countedWrites, countedPipelines};
}

void expectNoneCounted(const SteadyCounts& counts) {
    if (kCountingAllocations) {
        EXPECT_EQ(counts.allocations, 0);
    }
    EXPECT_EQ(counts.writes, 0);
    EXPECT_EQ(counts.pipelines, 0);
}

// `samples`: MSAA samples per pixel.
void expectSteadyFrames(const vk::Context& context, std::uint32_t samples, bool cycleDisplay) {
    SceneOptions options;
    options.lightCount = 9;
    options.lightMarkers = true;
    options.path = testRenderPath();
    options.deferredShading = testDeferredShading();
    Session session(options);  // the built-in scene, animated lights
    HeadlessRenderer renderer(context, session.scene(), {96, 64}, HdrPrecision::Float32,
                              embeddedShaderCode(), samples);
    expectNoneCounted(countSteadyFrames(renderer, session, cycleDisplay));
    // The counters work: an allocation is counted, and so is a pipeline for a new view.
    allocations = 0;
    countAllocations = true;
    int* volatile planted = new int(7);  // volatile: the pair must not be optimised away
    delete planted;
    countAllocations = false;
    EXPECT_EQ(allocations, kCountingAllocations ? 1 : 0);
    pipelinesCreated = 0;
    renderer.render(
        [&](int) {
            FrameInput input = session.frameInput(1.5f);
            input.shading.view = View::Normal;
            return input;
        },
        1);
    EXPECT_EQ(pipelinesCreated, 1);
}

TEST_F(SteadyState, FramesAllocateNothingWriteNoDescriptorsCreateNoPipelines) {
    expectSteadyFrames(context(), 1, false);
}

TEST_F(SteadyState, HoldsWithMsaaAndChangingToneMapping) {
    const auto counts =
        supportedSampleCounts(context(), HdrPrecision::Float32, Renderer::kDepthFormat);
    if (std::find(counts.begin(), counts.end(), 4u) == counts.end()) {
        GTEST_SKIP() << "the device has no 4x MSAA for the HDR target";
    }
    expectSteadyFrames(context(), 4, true);
}

// With an environment and its skybox the same holds: its tables are computed in the first
// frames, and its descriptors were written when the renderer was made.
TEST_F(SteadyState, EnvironmentFramesAllocateNothingWriteNoDescriptorsCreateNoPipelines) {
    SceneOptions options;
    options.lightCount = 3;
    options.path = testRenderPath();
    options.deferredShading = testDeferredShading();
    options.environment.kind = EnvironmentKind::Sky;
    options.splitRight = ShadingConfig{ShadingModel::BlinnPhong, View::Final, {}};
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {96, 64});
    renderer.renderer().setEnvironment(buildEnvironmentMap(session.environment()));
    expectNoneCounted(countSteadyFrames(renderer, session, false));
}

}  // namespace
}  // namespace shadelab::testing
