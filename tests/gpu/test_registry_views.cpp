// Every view of the shading registry, on every model that offers it, against the view's own
// CPU reference function (its registry row), pixel by pixel. A view added to the registry is
// compared here without further code.
#include <gtest/gtest.h>

#include <algorithm>

#include "gpu_fixture.hpp"
#include "reference_compare.hpp"
#include "shading/conversions.hpp"
#include "shading/registry.hpp"
#include "test_scenes.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 128;
constexpr std::uint32_t kHeight = 96;
// As tests/gpu/test_shading_models.cpp: float against double, a few ulp per operation.
constexpr Tolerance kTolerance{2e-5, 2e-3};

class RegistryViews : public GpuTest, public ::testing::WithParamInterface<ShadingModel> {};

TEST_P(RegistryViews, EveryViewMatchesItsReference) {
    const ShadingModel model = GetParam();
    Material material;
    material.name = "registry views";
    material.diffuse = {0.7f, 0.4f, 0.25f};
    material.specular = {0.5f, 0.45f, 0.4f};
    material.emissive = {0.02f, 0.01f, 0.0f};
    material.shininess = 24.0f;
    material.metalness = 0.3f;
    const Scene scene = makeSphereAndPlane({}, material, material);
    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const FlyCamera camera = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    const std::vector<PointLight> lights = {{{2.5f, 4.0f, 3.5f}, {1.0f, 0.9f, 0.8f}},
                                            {{-3.0f, 2.5f, 1.0f}, {0.3f, 0.5f, 1.0f}}};
    // pbr-custom with the newest term of each kind; the other models ignore the choice.
    const PbrTerms terms{ndfs().back().id, maskings().back().id, diffuses().back().id};
    FrameInput input = makeInput(camera, float(kWidth) / kHeight, lights,
                                 {model, View::Final, terms}, {0.05f, 0.06f, 0.07f});

    reference::SceneLighting lighting;
    lighting.camera = glm::dvec3(input.cameraPosition);
    lighting.ambient = glm::dvec3(input.ambient);
    for (const PointLight& light : input.lights) {
        lighting.lights.push_back({glm::dvec3(light.position), glm::dvec3(light.color)});
    }
    const reference::MaterialParams params = reference::toReference(material);
    for (const View view : viewsFor(model)) {
        const ViewRow& row = rowOf(view);
        const Comparison result = compareWithReference(
            renderer, input, view,
            [&](const reference::ShadingPoint& point) {
                return row.reference({model, params, terms, point, lighting});
            },
            kTolerance);
        EXPECT_GT(result.pixels, 4000) << row.name;
        EXPECT_EQ(result.failures, 0) << row.name << ": " << describe(result);
    }
}

INSTANTIATE_TEST_SUITE_P(Models, RegistryViews,
                         ::testing::Values(ShadingModel::BlinnPhong, ShadingModel::Pbr,
                                           ShadingModel::PbrCustom),
                         [](const auto& testInfo) {
                             std::string name(rowOf(testInfo.param).name);
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

}  // namespace
}  // namespace shadelab::testing
