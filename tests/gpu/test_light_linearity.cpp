// Radiance is linear in the lights: with N lights, the image equals the sum of the N
// single-light images minus (N - 1) times the no-light image (ambient + emission, which
// each single-light image also contains). Checks that the shaders loop over exactly the
// active lights, read each one's own data and count ambient and emission once.
#include <gtest/gtest.h>

#include "app/light_rig.hpp"
#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "shared/gpu_types.h"
#include "test_scenes.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 128;
constexpr std::uint32_t kHeight = 96;

struct LinearityCase {
    const char* name;
    ShadingModel model;
    std::size_t lights;
};

void PrintTo(const LinearityCase& c, std::ostream* out) {
    *out << c.name;
}

class LightLinearity : public GpuTest, public ::testing::WithParamInterface<LinearityCase> {};

TEST_P(LightLinearity, ImageIsTheSumOfSingleLightImages) {
    const LinearityCase& c = GetParam();
    Material material;
    material.name = "test";
    material.diffuse = {0.7f, 0.5f, 0.3f};
    material.specular = {0.4f, 0.4f, 0.4f};
    material.emissive = {0.03f, 0.0f, 0.05f};
    material.shininess = 48.0f;
    material.metalness = 0.3f;
    const Scene scene = makeSphereAndPlane({}, material, material);
    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const FlyCamera camera = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    const std::vector<PointLight> all = LightRig(scene.bounds).lightsAt(0.0, c.lights);
    ASSERT_EQ(all.size(), c.lights);
    const glm::vec3 ambient(0.05f, 0.06f, 0.07f);
    auto render = [&](const std::vector<PointLight>& lights) {
        return renderer.render(makeInput(camera, float(kWidth) / kHeight, lights,
                                         {c.model, View::Final, {}}, ambient));
    };

    const FrameImages combined = render(all);
    const FrameImages none = render({});
    std::vector<double> sum(combined.linear.size(), 0.0);
    for (std::size_t i = 0; i < all.size(); ++i) {
        const FrameImages single = render({all[i]});
        for (std::size_t k = 0; k < sum.size(); ++k) {
            sum[k] += single.linear[k];
        }
    }
    double worst = 0.0;
    double largest = 0.0;
    for (std::size_t k = 0; k < sum.size(); k += 4) {  // RGB of covered pixels
        if (combined.linear[k + 3] < 0.5f) {
            continue;
        }
        for (int channel = 0; channel < 3; ++channel) {
            const double expected =
                sum[k + channel] - double(all.size() - 1) * none.linear[k + channel];
            const double got = combined.linear[k + channel];
            // Float summation in the shader: a few ulp of the largest term, relative.
            worst = std::max(worst, std::abs(got - expected) / std::max(std::abs(expected), 1e-2));
            largest = std::max(largest, got);
        }
    }
    std::printf("%s: worst relative difference %.3g, brightest channel %.3f\n", c.name, worst,
                largest);
    EXPECT_LT(worst, 1e-5);
    EXPECT_GT(largest, 0.2);  // the lights really lit the scene
}

const LinearityCase kCases[] = {
    {"blinn_phong_3_lights", ShadingModel::BlinnPhong, 3},
    {"blinn_phong_8_lights", ShadingModel::BlinnPhong, 8},
    {"pbr_3_lights", ShadingModel::Pbr, 3},
    {"pbr_8_lights", ShadingModel::Pbr, 8},
};
INSTANTIATE_TEST_SUITE_P(Cases, LightLinearity, ::testing::ValuesIn(kCases),
                         [](const auto& testInfo) { return std::string(testInfo.param.name); });

}  // namespace
}  // namespace shadelab::testing
