// The most materials a scene may have: all of them live in one storage buffer, and each
// draw binds its own as a uniform block at a 32-bit dynamic offset into it
// (render/gpu_scene.hpp). Real devices allow hundreds of thousands, too many for a test scene,
// so the check is tested with small and with 64-bit ranges.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "render/gpu_scene.hpp"
#include "shared/gpu_types.h"
#include "util/errors.hpp"

namespace shadelab {
namespace {

constexpr std::uint64_t kStride = sizeof(gpu::GpuMaterial);

TEST(MaterialLimit, AsManyMaterialsAsTheStorageRangeHoldsAreAccepted) {
    EXPECT_NO_THROW(checkMaterialCount("scene.obj", 1, kStride));
    EXPECT_NO_THROW(checkMaterialCount("scene.obj", 4, 4 * kStride + kStride - 1));
}

TEST(MaterialLimit, OneMoreIsAOneLineErrorNamingTheSceneAndBothCounts) {
    try {
        checkMaterialCount("model.gltf", 5, 4 * kStride + kStride - 1);
        FAIL() << "5 materials in a range of 4 were accepted";
    } catch (const UserError& error) {
        const std::string message = error.what();
        EXPECT_EQ(message, "model.gltf: 5 materials, more than the 4 the device can bind");
        EXPECT_EQ(message.find('\n'), std::string::npos);
    }
}

TEST(MaterialLimit, TheDynamicOffsetBoundsRangesBeyondFourGibibytes) {
    // A 32-bit offset reaches material (2^32 - 1) / stride at most, whatever the range.
    const std::uint64_t offsetLimit = 0xffffffffull / kStride;
    const std::uint64_t hugeRange = std::uint64_t(1) << 40;
    EXPECT_NO_THROW(checkMaterialCount("big.glb", offsetLimit, hugeRange));
    EXPECT_THROW(checkMaterialCount("big.glb", offsetLimit + 1, hugeRange), UserError);
}

}  // namespace
}  // namespace shadelab
