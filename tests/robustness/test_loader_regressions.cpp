// Regressions the fuzzer and the bad-input matrix found in loading, each with the fix it led to.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "scene/obj/obj_loader.hpp"
#include "scene/scene_loader.hpp"
#include "scene/text_input.hpp"
#include "user_error.hpp"
#include "util/errors.hpp"

namespace shadelab {
namespace {

constexpr std::string_view kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

using testing_support::userErrorOf;

std::filesystem::path writeModel(const std::string& name, std::string_view text) {
    const auto folder = std::filesystem::path(::testing::TempDir()) / "shadelab_robustness";
    std::filesystem::create_directories(folder);
    const auto path = folder / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

// Found by fuzz_obj (UndefinedBehaviorSanitizer): the NUL check passed an empty view's null
// data() to memchr, which is undefined even for length 0. A default string_view is what a
// caller without a material library passes.
TEST(LoaderRegressions, EmptyMaterialTextWithNullData) {
    const std::string_view noMaterials;
    ASSERT_EQ(noMaterials.data(), nullptr);
    const Scene scene = loadObjFromText(kTriangle, noMaterials, "model");
    EXPECT_EQ(scene.triangleCount(), 1u);
    EXPECT_EQ(checkTextEncoding(noMaterials, "empty"), "");
    EXPECT_EQ(userErrorOf([] { loadObjFromText(std::string_view(), "", "model"); }),
              "model: is empty, no faces to render");
}

// Found by fuzz_obj (a NaN vertex position): "0e3804" is 0 to us, but tinyobjloader computes
// 0 * 5^3804 = 0 * inf = NaN, and 1<320 zeros>e-300 (1e20) as inf. Numbers with an exponent above
// 400 or more than 300 digits are refused; everything before that reads correctly there.
TEST(LoaderRegressions, NumbersTinyobjloaderWouldReadAsNanOrInf) {
    const std::string tooLong = "1" + std::string(320, '0') + "e-300";
    for (const std::string& number : {std::string("0e3804"), std::string("0.0e+442"), tooLong}) {
        SCOPED_TRACE(number);
        const std::string obj = "v " + number + " 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        EXPECT_EQ(userErrorOf([&] { loadObjFromText(obj, "", "model"); }),
                  "model:1: '" + number.substr(0, 40) + (number.size() > 40 ? "..." : "") +
                      "' has more than 300 digits or an exponent above 400");
        const std::string mtl = "newmtl a\nKd " + number + " 0 0\n";
        EXPECT_NE(userErrorOf([&] {
                      loadObjFromText("usemtl a\n" + std::string(kTriangle), mtl, "model");
                  }),
                  "");
    }
    // At the limits tinyobjloader still gets the value right.
    const Scene scene = loadObjFromText(
        "v 0e400 1e-400 1" + std::string(299, '0') + "e-300\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "",
        "model");
    ASSERT_EQ(scene.vertices.size(), 3u);
    EXPECT_EQ(scene.bounds.min, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(scene.bounds.max.z, 0.1f);
}

// Reading a device never ends (/dev/zero) or waits for input (a terminal): it is refused
// instead of exhausting memory.
TEST(LoaderRegressions, DevicesAreRefused) {
    EXPECT_EQ(userErrorOf([] { readTextFile("/dev/zero", "/dev/zero"); }),
              "/dev/zero: is a character device, not a regular file");
    EXPECT_EQ(userErrorOf([] { loadObjFile("/dev/null"); }),
              "/dev/null: is a character device, not a regular file");
}

// The loader takes any float, but single-precision framing and shading overflow long before
// FLT_MAX: such models rendered silently empty, with a NaN camera. They are refused with one
// line; models up to the limit work (test_large_scenes.cpp shows they render correctly).
TEST(LoaderRegressions, CoordinatesBeyondTheRenderRangeAreRefused) {
    const auto huge = writeModel("huge.obj", "v 3.4e38 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
    EXPECT_EQ(userErrorOf([&] {
                  loadScene(huge.string(), {false, std::nullopt});
              }),
              huge.string() +
                  ": coordinates reach 3.4e+38; shadelab renders models within 1e16 units of "
                  "the origin");
    const auto negative = writeModel("negative.obj", "v 0 0 0\nv -2e16 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_NE(userErrorOf([&] {
                  loadScene(negative.string(), {false, std::nullopt});
              }).find("reach 2e+16"),
              std::string::npos);
    const auto limit = writeModel("limit.obj", "v 1e16 0 0\nv 0 -1e16 0\nv 0 0 1e16\nf 1 2 3\n");
    EXPECT_EQ(loadScene(limit.string(), {false, std::nullopt}).triangleCount(), 1u);
    EXPECT_GT(loadScene("").triangleCount(), 0u);  // the built-in scene
}

}  // namespace
}  // namespace shadelab
