// The README's picture of the split-sum error: renders a white metal sphere on a white
// dielectric plane under the procedural sky (as the SplitSumError test does, map turned by
// 30 degrees) and integrates the full environment integral on the CPU at every covered pixel
// (src/shading/environment_reference.cpp: one jittered sample per map texel). Writes
// split_sum.pfm, reference.pfm (radiance) into OUT_DIR; scripts/docs/make_images.py turns them
// into the figure. Takes minutes: 524288 samples at each of a few thousand pixels.
//   shadelab_split_sum_error_map OUT_DIR [SHININESS]
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "gpu_fixture.hpp"
#include "io/image_files.hpp"
#include "render/headless.hpp"
#include "scene/environment.hpp"
#include "shading/conversions.hpp"
#include "shading/environment_reference.hpp"
#include "test_scenes.hpp"
#include "util/errors.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 96;
constexpr std::uint32_t kHeight = 72;
constexpr float kRotation = 30.0f;

int run(const std::filesystem::path& out, float shininess) {
    keepDriverLoaded();
    auto log = std::make_shared<vk::ValidationLog>();
    vk::ContextOptions options;
    options.validation = true;
    options.log = log;
    const vk::Context context(options);
    const Material metal = whiteMaterial("metal", 1.0f, shininess);
    const Material dielectric = whiteMaterial("dielectric", 0.0f, shininess);
    const Scene scene = makeSphereAndPlane({}, metal, dielectric);
    HeadlessRenderer renderer(context, scene, VkExtent2D{kWidth, kHeight});
    const EnvironmentMap map = makeSky(EnvironmentSettings{}.sunDirection);
    renderer.renderer().setEnvironment(map);

    const FlyCamera camera = makeCamera({0.0f, 2.2f, 4.2f}, {0.0f, 0.7f, 0.0f}, 45.0f);
    const ShadingConfig shading{ShadingModel::Pbr, View::Final, {}};
    FrameInput input = makeInput(camera, float(kWidth) / kHeight, {}, shading);
    input.environmentLit = true;
    input.environmentRotationDegrees = kRotation;
    input.skybox = false;
    const std::vector<ShadedPixel> pixels = shadedPixels(renderer, input);

    std::vector<float> splitSum(std::size_t(kWidth) * kHeight * 4, 0.0f);
    std::vector<float> reference(splitSum.size(), 0.0f);
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
        for (std::size_t k = next++; k < pixels.size(); k = next++) {
            const ShadedPixel& p = pixels[k];
            const glm::dvec3 v = glm::normalize(glm::dvec3(camera.position) - p.position);
            const bool sphere = p.position.y > 1e-3;
            const glm::dvec3 want = reference::environmentReference(
                shading.model, reference::toReference(sphere ? metal : dielectric), {}, p.normal, v,
                map, kRotation, 1.0);
            const std::size_t i = (std::size_t(p.y) * kWidth + p.x) * 4;
            for (int ch = 0; ch < 3; ++ch) {
                splitSum[i + ch] = float(p.radiance[ch]);
                reference[i + ch] = float(want[ch]);
            }
            splitSum[i + 3] = reference[i + 3] = 1.0f;
        }
    };
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < std::max(1u, std::thread::hardware_concurrency()); ++t) {
        threads.emplace_back(worker);
    }
    for (std::thread& thread : threads) {
        thread.join();
    }
    std::filesystem::create_directories(out);
    writePfm(out / "split_sum.pfm", kWidth, kHeight, splitSum);
    writePfm(out / "reference.pfm", kWidth, kHeight, reference);
    if (log->count() != 0) {
        std::fprintf(stderr, "split_sum_error_map: validation: %s\n", log->lastMessage().c_str());
        return 1;
    }
    std::printf("wrote %s and %s\n", (out / "split_sum.pfm").c_str(),
                (out / "reference.pfm").c_str());
    return 0;
}

}  // namespace
}  // namespace shadelab::testing

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: shadelab_split_sum_error_map OUT_DIR [SHININESS]\n");
        return 2;
    }
    try {
        return shadelab::testing::run(argv[1], argc > 2 ? std::strtof(argv[2], nullptr) : 8.0f);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "split_sum_error_map: %s\n", error.what());
        return 1;
    }
}
