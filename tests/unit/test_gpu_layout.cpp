#include <gtest/gtest.h>

#include <cstddef>

#include "shared/gpu_types.h"

namespace shadelab::gpu {
namespace {

// The static_asserts in src/render/gpu_types_layout.cpp guard the build; this repeats the
// std140 offsets as a test so that a change shows up in the test report too.
TEST(GpuLayout, FrameUniformsFollowStd140) {
    EXPECT_EQ(offsetof(FrameUniforms, viewProjection), 0u);
    EXPECT_EQ(offsetof(FrameUniforms, cameraPosition), 64u);
    EXPECT_EQ(offsetof(FrameUniforms, ambient), 80u);
    EXPECT_EQ(offsetof(FrameUniforms, lightInfo), 96u);
    EXPECT_EQ(offsetof(FrameUniforms, viewport), 112u);
    EXPECT_EQ(offsetof(FrameUniforms, inverseViewProjection), 128u);
    EXPECT_EQ(offsetof(FrameUniforms, environment), 192u);
    EXPECT_EQ(sizeof(FrameUniforms), 208u);
}

TEST(GpuLayout, StorageStructsFollowStd430) {
    EXPECT_EQ(sizeof(GpuLight), 32u);
    EXPECT_EQ(offsetof(GpuLight, color), 16u);
    EXPECT_EQ(sizeof(GpuMaterial), 64u);
    EXPECT_EQ(offsetof(GpuMaterial, params), 48u);
}

TEST(GpuLayout, MaximumLightsFitTheLightBuffer) {
    // 1024 lights of 32 bytes exceed the 16 KiB uniform range every device guarantees,
    // which is why lights live in a storage buffer.
    EXPECT_GE(SL_MAX_LIGHTS, 1024);
    EXPECT_GT(SL_MAX_LIGHTS * sizeof(GpuLight), 16384u);
}

}  // namespace
}  // namespace shadelab::gpu
