// The shading models on the GPU against the double-precision CPU reference (src/shading/),
// pixel by pixel: the reference is evaluated on exactly the position and normal the GPU
// used for each pixel (read back from the position and normal views).
#include <gtest/gtest.h>

#include "gpu_fixture.hpp"
#include "reference_compare.hpp"
#include "shared/gpu_types.h"
#include "test_scenes.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 160;
constexpr std::uint32_t kHeight = 120;

// |gpu - reference| <= 2e-5 + 2e-3 |reference| per channel. The GPU computes in float:
// l, v, h and their dot products carry relative errors near 1e-7, and (n.h)^alpha_p
// multiplies the error of n.h by alpha_p (1e-4 at alpha_p = 1000); pow/exp2/log2 on GPUs
// (lavapipe's LLVM included) are accurate to a few ulp. 2e-3 covers that with margin, yet a
// wrong constant (pi vs 2 pi, (alpha+2)/8 vs /2pi), a missing clamp or a swapped vector is
// off by far more than 1%. The absolute part judges values that should be zero.
constexpr Tolerance kTolerance{2e-5, 2e-3};

struct ModelCase {
    const char* name;
    ShadingModel model;
    float shininess;
    float metalness;
    int lights;
    bool backlit = false;  // light 0 behind the sphere: grazing h.v, where F and G vary most
    PbrTerms terms{};      // used by pbr-custom only
};

// Test names already say what a case is; this keeps gtest from dumping the bytes.
void PrintTo(const ModelCase& c, std::ostream* out) {
    *out << c.name;
}

Material caseMaterial(const ModelCase& c) {
    Material m;
    m.name = c.name;
    m.diffuse = {0.8f, 0.35f, 0.2f};
    m.specular = {0.5f, 0.45f, 0.4f};
    m.emissive = {0.02f, 0.01f, 0.0f};
    m.shininess = c.shininess;
    m.metalness = c.metalness;
    return m;
}

std::vector<PointLight> testLights(int count, bool backlit = false) {
    const PointLight front{{2.5f, 4.0f, 3.5f}, {1.0f, 0.9f, 0.8f}};
    const PointLight back{{-2.0f, 1.8f, -3.0f}, {1.0f, 0.9f, 0.8f}};
    const std::vector<PointLight> all = {
        backlit ? back : front,
        {{-3.0f, 2.5f, 1.0f}, {0.3f, 0.5f, 1.0f}},
        {{0.5f, 6.0f, -3.0f}, {0.8f, 1.0f, 0.4f}},
    };
    return {all.begin(), all.begin() + count};
}

reference::SceneLighting referenceLighting(const FrameInput& input) {
    reference::SceneLighting lighting;
    lighting.camera = glm::dvec3(input.cameraPosition);
    lighting.ambient = glm::dvec3(input.ambient);
    for (const PointLight& light : input.lights) {
        lighting.lights.push_back({glm::dvec3(light.position), glm::dvec3(light.color)});
    }
    return lighting;
}

class ShadingModels : public GpuTest, public ::testing::WithParamInterface<ModelCase> {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        material_ = caseMaterial(GetParam());
        scene_ = makeSphereAndPlane({}, material_, material_);
        renderer_ =
            std::make_unique<HeadlessRenderer>(context(), scene_, VkExtent2D{kWidth, kHeight});
        lights_ = testLights(GetParam().lights, GetParam().backlit);
        input_ =
            makeInput(camera_, float(kWidth) / kHeight, lights_,
                      {GetParam().model, View::Final, GetParam().terms}, {0.05f, 0.06f, 0.07f});
    }
    void TearDown() override {
        renderer_.reset();
        GpuTest::TearDown();
    }

    Material material_;
    Scene scene_;
    FlyCamera camera_ = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    std::vector<PointLight> lights_;
    FrameInput input_;
    std::unique_ptr<HeadlessRenderer> renderer_;
};

TEST_P(ShadingModels, FinalRadianceMatchesTheReference) {
    const ModelCase& c = GetParam();
    const reference::MaterialParams material = reference::toReference(material_);
    // The reference reads what each model means from its own statement (brdf.hpp).
    const PbrTerms terms = c.terms;
    const reference::SceneLighting lighting = referenceLighting(input_);
    const Comparison result = compareWithReference(
        *renderer_, input_, View::Final,
        [&](const reference::ShadingPoint& point) {
            return reference::shade(c.model, material, terms, point, lighting);
        },
        kTolerance);
    RecordProperty("worst_relative_error", std::to_string(result.worstRelative));
    std::printf("%s: %s\n", c.name, describe(result).c_str());
    EXPECT_GT(result.pixels, 8000);
    EXPECT_EQ(result.failures, 0) << describe(result);
}

const ModelCase kModelCases[] = {
    {"blinn_phong_shininess1", ShadingModel::BlinnPhong, 1, 0, 1},
    {"blinn_phong_shininess32", ShadingModel::BlinnPhong, 32, 0, 1},
    {"blinn_phong_shininess1000", ShadingModel::BlinnPhong, 1000, 0, 1},
    {"blinn_phong_shininess32_3lights", ShadingModel::BlinnPhong, 32, 0, 3},
    {"blinn_phong_shininess1000_3lights", ShadingModel::BlinnPhong, 1000, 0, 3},
    {"pbr_dielectric_shininess1", ShadingModel::Pbr, 1, 0, 1},
    {"pbr_dielectric_shininess32", ShadingModel::Pbr, 32, 0, 1},
    {"pbr_dielectric_shininess1000", ShadingModel::Pbr, 1000, 0, 1},
    {"pbr_metal_shininess1", ShadingModel::Pbr, 1, 1, 1},
    {"pbr_metal_shininess32", ShadingModel::Pbr, 32, 1, 1},
    {"pbr_metal_shininess1000", ShadingModel::Pbr, 1000, 1, 1},
    {"pbr_dielectric_shininess32_3lights", ShadingModel::Pbr, 32, 0, 3},
    {"pbr_metal_shininess1000_3lights", ShadingModel::Pbr, 1000, 1, 3},
    {"pbr_half_metal_shininess32_3lights", ShadingModel::Pbr, 32, 0.5f, 3},
    {"blinn_phong_shininess32_backlit", ShadingModel::BlinnPhong, 32, 0, 1, true},
    {"pbr_dielectric_shininess32_backlit", ShadingModel::Pbr, 32, 0, 1, true},
    {"pbr_metal_shininess32_backlit", ShadingModel::Pbr, 32, 1, 1, true},
    {"pbr_dielectric_shininess1_backlit", ShadingModel::Pbr, 1, 0, 1, true},
    // pbr-custom: its default (GGX), then each alternative term on its own.
    {"custom_default_dielectric_shininess32", ShadingModel::PbrCustom, 32, 0, 1},
    {"custom_default_metal_shininess1000", ShadingModel::PbrCustom, 1000, 1, 1},
    {"custom_default_dielectric_shininess1_3lights", ShadingModel::PbrCustom, 1, 0, 3},
    {"custom_default_metal_shininess32_backlit", ShadingModel::PbrCustom, 32, 1, 1, true},
    {"custom_beckmann_shininess32",
     ShadingModel::PbrCustom,
     32,
     0,
     1,
     false,
     {Ndf::Beckmann, Masking::CookTorrance, DiffuseTerm::Lambert}},
    {"custom_beckmann_shininess1000_backlit",
     ShadingModel::PbrCustom,
     1000,
     1,
     1,
     true,
     {Ndf::Beckmann, Masking::CookTorrance, DiffuseTerm::Lambert}},
    {"custom_blinn_phong_ndf_shininess8",
     ShadingModel::PbrCustom,
     8,
     0,
     1,
     false,
     {Ndf::BlinnPhong, Masking::CookTorrance, DiffuseTerm::Lambert}},
    {"custom_smith_ggx_shininess8",
     ShadingModel::PbrCustom,
     8,
     0,
     1,
     false,
     {Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Lambert}},
    {"custom_smith_ggx_shininess32_backlit",
     ShadingModel::PbrCustom,
     32,
     1,
     1,
     true,
     {Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Lambert}},
    {"custom_schlick_ggx_shininess8",
     ShadingModel::PbrCustom,
     8,
     0,
     1,
     false,
     {Ndf::Ggx, Masking::SchlickGgx, DiffuseTerm::Lambert}},
    {"custom_schlick_ggx_shininess32_backlit",
     ShadingModel::PbrCustom,
     32,
     0,
     1,
     true,
     {Ndf::Ggx, Masking::SchlickGgx, DiffuseTerm::Lambert}},
    {"custom_burley_shininess8",
     ShadingModel::PbrCustom,
     8,
     0,
     1,
     false,
     {Ndf::Ggx, Masking::CookTorrance, DiffuseTerm::Burley}},
    {"custom_burley_shininess1_backlit",
     ShadingModel::PbrCustom,
     1,
     0.5f,
     1,
     true,
     {Ndf::Ggx, Masking::CookTorrance, DiffuseTerm::Burley}},
    {"custom_all_alternatives_3lights",
     ShadingModel::PbrCustom,
     64,
     0.3f,
     3,
     false,
     {Ndf::Beckmann, Masking::SmithGgx, DiffuseTerm::Burley}},
    // GTR1 (Berry): a broad lobe at low shininess, its series branch (a^2 - 1 near 0) at 0.1.
    {"custom_gtr1_shininess32",
     ShadingModel::PbrCustom,
     32,
     0,
     1,
     false,
     {Ndf::Gtr1, Masking::CookTorrance, DiffuseTerm::Lambert}},
    {"custom_gtr1_metal_shininess1000_backlit",
     ShadingModel::PbrCustom,
     1000,
     1,
     1,
     true,
     {Ndf::Gtr1, Masking::CookTorrance, DiffuseTerm::Lambert}},
    {"custom_gtr1_shininess0_1_3lights",
     ShadingModel::PbrCustom,
     0.1f,
     0.5f,
     3,
     false,
     {Ndf::Gtr1, Masking::CookTorrance, DiffuseTerm::Burley}},
    // Multiple-scattering compensation: its lobe is largest on rough metals. It reads E(mu)
    // from the renderer's Monte Carlo tables; the reference interpolates the same nodes
    // computed exactly, and the two agree to 6e-4 relative on lavapipe.
    {"multiscatter_metal_shininess1_3lights",
     ShadingModel::PbrCustom,
     1,
     1,
     3,
     false,
     {Ndf::Ggx, Masking::CookTorrance, DiffuseTerm::Lambert, true}},
    {"multiscatter_half_metal_smith_ggx_shininess8_backlit",
     ShadingModel::PbrCustom,
     8,
     0.5f,
     1,
     true,
     {Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Burley, true}},
    {"multiscatter_dielectric_beckmann_shininess32",
     ShadingModel::PbrCustom,
     32,
     0,
     1,
     false,
     {Ndf::Beckmann, Masking::CookTorrance, DiffuseTerm::Lambert, true}},
};
INSTANTIATE_TEST_SUITE_P(Cases, ShadingModels, ::testing::ValuesIn(kModelCases),
                         [](const auto& testInfo) { return std::string(testInfo.param.name); });

// ---- Component views (README, term views) ----------------------------------------------------

struct TermCase {
    const char* name;
    ShadingModel model;
    View view;
    reference::Term term;
    float shininess;
    float metalness;
    bool backlit = false;
    PbrTerms terms{};  // used by pbr-custom only
};

void PrintTo(const TermCase& c, std::ostream* out) {
    *out << c.name;
}

class ComponentViews : public GpuTest, public ::testing::WithParamInterface<TermCase> {};

TEST_P(ComponentViews, TermMatchesTheReference) {
    const TermCase& c = GetParam();
    const ModelCase modelCase{c.name, c.model, c.shininess, c.metalness, 1};
    const Material material = caseMaterial(modelCase);
    const Scene scene = makeSphereAndPlane({}, material, material);
    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const FlyCamera camera = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    const std::vector<PointLight> lights = testLights(2, c.backlit);  // light 1 must not matter
    const FrameInput input = makeInput(camera, float(kWidth) / kHeight, lights,
                                       {c.model, View::Final, c.terms}, {0.05f, 0.06f, 0.07f});
    const reference::MaterialParams params = reference::toReference(material);
    // The reference reads what each model means from its own statement (brdf.hpp).
    const PbrTerms terms = c.terms;
    const reference::SceneLighting lighting = referenceLighting(input);
    const Comparison result = compareWithReference(
        renderer, input, c.view,
        [&](const reference::ShadingPoint& point) {
            return reference::term(c.model, c.term, params, terms, point, lighting);
        },
        kTolerance);
    std::printf("%s: %s\n", c.name, describe(result).c_str());
    EXPECT_GT(result.pixels, 8000);
    EXPECT_EQ(result.failures, 0) << describe(result);
}

using reference::Term;
const TermCase kTermCases[] = {
    {"bp_ambient", ShadingModel::BlinnPhong, View::Ambient, Term::Ambient, 32, 0},
    {"bp_emissive", ShadingModel::BlinnPhong, View::Emissive, Term::Emissive, 32, 0},
    {"bp_diffuse", ShadingModel::BlinnPhong, View::Diffuse, Term::Diffuse, 32, 0},
    {"bp_specular", ShadingModel::BlinnPhong, View::Specular, Term::Specular, 32, 0},
    {"bp_specular_shininess1000", ShadingModel::BlinnPhong, View::Specular, Term::Specular, 1000,
     0},
    {"bp_n_dot_l", ShadingModel::BlinnPhong, View::NDotL, Term::NDotL, 32, 0},
    {"bp_n_dot_h", ShadingModel::BlinnPhong, View::NDotH, Term::NDotH, 32, 0},
    {"bp_n_dot_v", ShadingModel::BlinnPhong, View::NDotV, Term::NDotV, 32, 0},
    {"bp_h_dot_v", ShadingModel::BlinnPhong, View::HDotV, Term::HDotV, 32, 0},
    {"pbr_D", ShadingModel::Pbr, View::D, Term::D, 32, 0},
    {"pbr_D_shininess1000", ShadingModel::Pbr, View::D, Term::D, 1000, 0},
    {"pbr_F_dielectric", ShadingModel::Pbr, View::F, Term::F, 32, 0},
    {"pbr_F_metal", ShadingModel::Pbr, View::F, Term::F, 32, 1},
    {"pbr_G", ShadingModel::Pbr, View::G, Term::G, 32, 0},
    {"pbr_F0_half_metal", ShadingModel::Pbr, View::F0, Term::F0, 32, 0.5f},
    {"pbr_diffuse", ShadingModel::Pbr, View::Diffuse, Term::Diffuse, 32, 0},
    {"pbr_specular", ShadingModel::Pbr, View::Specular, Term::Specular, 32, 0},
    {"pbr_specular_metal", ShadingModel::Pbr, View::Specular, Term::Specular, 1000, 1},
    {"pbr_ambient", ShadingModel::Pbr, View::Ambient, Term::Ambient, 32, 0},
    {"pbr_emissive", ShadingModel::Pbr, View::Emissive, Term::Emissive, 32, 0},
    {"pbr_n_dot_v", ShadingModel::Pbr, View::NDotV, Term::NDotV, 32, 0},
    {"pbr_n_dot_l", ShadingModel::Pbr, View::NDotL, Term::NDotL, 32, 0},
    {"pbr_n_dot_h", ShadingModel::Pbr, View::NDotH, Term::NDotH, 32, 0},
    {"pbr_h_dot_v", ShadingModel::Pbr, View::HDotV, Term::HDotV, 32, 0},
    {"pbr_F_dielectric_backlit", ShadingModel::Pbr, View::F, Term::F, 32, 0, true},
    {"pbr_F_metal_backlit", ShadingModel::Pbr, View::F, Term::F, 32, 1, true},
    {"pbr_G_backlit", ShadingModel::Pbr, View::G, Term::G, 32, 0, true},
    {"pbr_D_backlit", ShadingModel::Pbr, View::D, Term::D, 8, 0, true},
    {"pbr_diffuse_backlit", ShadingModel::Pbr, View::Diffuse, Term::Diffuse, 32, 0, true},
    {"pbr_specular_backlit", ShadingModel::Pbr, View::Specular, Term::Specular, 32, 0, true},
    {"bp_specular_backlit", ShadingModel::BlinnPhong, View::Specular, Term::Specular, 32, 0, true},
    // pbr-custom's term views show the selected terms.
    {"custom_D_ggx", ShadingModel::PbrCustom, View::D, Term::D, 32, 0},
    {"custom_D_ggx_shininess1000", ShadingModel::PbrCustom, View::D, Term::D, 1000, 0},
    {"custom_D_ggx_backlit", ShadingModel::PbrCustom, View::D, Term::D, 8, 0, true},
    {"custom_D_beckmann",
     ShadingModel::PbrCustom,
     View::D,
     Term::D,
     32,
     0,
     false,
     {Ndf::Beckmann, Masking::CookTorrance, DiffuseTerm::Lambert}},
    {"custom_D_beckmann_backlit",
     ShadingModel::PbrCustom,
     View::D,
     Term::D,
     2,
     0,
     true,
     {Ndf::Beckmann, Masking::CookTorrance, DiffuseTerm::Lambert}},
    {"custom_G_smith_ggx",
     ShadingModel::PbrCustom,
     View::G,
     Term::G,
     8,
     0,
     true,
     {Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Lambert}},
    {"custom_G_schlick_ggx",
     ShadingModel::PbrCustom,
     View::G,
     Term::G,
     8,
     0,
     true,
     {Ndf::Ggx, Masking::SchlickGgx, DiffuseTerm::Lambert}},
    {"custom_diffuse_burley",
     ShadingModel::PbrCustom,
     View::Diffuse,
     Term::Diffuse,
     8,
     0,
     true,
     {Ndf::Ggx, Masking::CookTorrance, DiffuseTerm::Burley}},
    {"custom_specular_all_alternatives",
     ShadingModel::PbrCustom,
     View::Specular,
     Term::Specular,
     16,
     1,
     true,
     {Ndf::Beckmann, Masking::SchlickGgx, DiffuseTerm::Burley}},
    {"custom_D_gtr1",
     ShadingModel::PbrCustom,
     View::D,
     Term::D,
     32,
     0,
     false,
     {Ndf::Gtr1, Masking::CookTorrance, DiffuseTerm::Lambert}},
    {"custom_D_gtr1_shininess0_1_backlit",
     ShadingModel::PbrCustom,
     View::D,
     Term::D,
     0.1f,
     0,
     true,
     {Ndf::Gtr1, Masking::CookTorrance, DiffuseTerm::Lambert}},
    {"custom_D_gtr1_shininess1000",
     ShadingModel::PbrCustom,
     View::D,
     Term::D,
     1000,
     0,
     false,
     {Ndf::Gtr1, Masking::CookTorrance, DiffuseTerm::Lambert}},
};
INSTANTIATE_TEST_SUITE_P(Terms, ComponentViews, ::testing::ValuesIn(kTermCases),
                         [](const auto& testInfo) { return std::string(testInfo.param.name); });

}  // namespace
}  // namespace shadelab::testing
