// Image-based lighting against the CPU reference: the white furnace (a uniform environment
// of radiance 1, where every pixel must show its surface's directional albedo) for every
// model and term choice, and the full environment integral (stratified Monte Carlo) of a
// sky and a high-contrast environment against the split-sum approximation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "scene/environment.hpp"
#include "shading/albedo.hpp"
#include "shading/conversions.hpp"
#include "shading/environment_reference.hpp"
#include "shared/gpu_types.h"
#include "test_scenes.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kSize = 64;

// Per-pixel surface data read back from the GPU's own position and normal views.
struct Pixel : ShadedPixel {
    bool sphere = false;
};

class EnvironmentLighting : public GpuTest {
  protected:
    // Sphere: white metal (M = 1, c_mat = 1); plane: white dielectric.
    void makeScene(float shininess) {
        metal_ = whiteMaterial("metal", 1.0f, shininess);
        dielectric_ = whiteMaterial("dielectric", 0.0f, shininess);
        scene_ = makeSphereAndPlane({}, metal_, dielectric_);
        renderer_ = std::make_unique<HeadlessRenderer>(context(), scene_, VkExtent2D{kSize, kSize});
    }
    void TearDown() override {
        renderer_.reset();
        GpuTest::TearDown();
    }

    // Renders the final image (and the position and normal views) lit by `map` only.
    std::vector<Pixel> render(const EnvironmentMap& map, const ShadingConfig& shading,
                              float rotation = 0.0f, float intensity = 1.0f) {
        renderer_->renderer().setEnvironment(map);
        FrameInput input = makeInput(camera_, 1.0f, {}, shading);
        input.environmentLit = true;
        input.environmentRotationDegrees = rotation;
        input.environmentIntensity = intensity;
        input.skybox = true;
        std::vector<Pixel> pixels;
        for (const ShadedPixel& shaded : shadedPixels(*renderer_, input)) {
            pixels.push_back({shaded, shaded.position.y > 1e-3});
        }
        return pixels;
    }

    glm::dvec3 viewDirection(const Pixel& p) const {
        return glm::normalize(glm::dvec3(camera_.position) - p.position);
    }

    FlyCamera camera_ = makeCamera({0.0f, 2.2f, 4.2f}, {0.0f, 0.7f, 0.0f}, 45.0f);
    Material metal_;
    Material dielectric_;
    Scene scene_;
    std::unique_ptr<HeadlessRenderer> renderer_;
};

EnvironmentMap uniformMap(float radiance) {
    EnvironmentMap map;
    map.texels.assign(std::size_t(kEnvironmentWidth) * kEnvironmentHeight,
                      glm::vec4(glm::vec3(radiance), 1.0f));
    return map;
}

// ---- White furnace ------------------------------------------------------------------------

struct FurnaceCase {
    const char* name;
    ShadingModel model;
    float shininess;
    PbrTerms terms{};
};

void PrintTo(const FurnaceCase& c, std::ostream* out) {
    *out << c.name;
}

class WhiteFurnace : public EnvironmentLighting,
                     public ::testing::WithParamInterface<FurnaceCase> {};

// The table is sampled with 2048 Hammersley points per texel and interpolated bilinearly
// between 64 x 64 texels over (n.v, a); the error is largest at grazing n.v, where the albedo
// changes fastest, and for GTR1, whose long tail 2048 samples resolve least well: 9.9e-3 worst
// on lavapipe (GTR1 with Smith masking, n.v 0.06), 1e-4 to 1e-3 for most choices. Twice that
// still catches a missing Fresnel factor or a swapped term.
constexpr double kFurnaceTolerance = 0.02;
constexpr double kFurnaceMinNDotV = 0.05;

TEST_P(WhiteFurnace, PixelsShowTheirDirectionalAlbedo) {
    const FurnaceCase& c = GetParam();
    makeScene(c.shininess);
    const std::vector<Pixel> pixels = render(uniformMap(1.0f), {c.model, View::Final, c.terms});
    // The albedo integral takes about 2 ms: check a spread of pixels over n.v, on both
    // surfaces (each sorted by n.v, every k-th).
    std::vector<const Pixel*> sphere;
    std::vector<const Pixel*> plane;
    for (const Pixel& p : pixels) {
        if (glm::dot(p.normal, viewDirection(p)) >= kFurnaceMinNDotV) {
            (p.sphere ? sphere : plane).push_back(&p);
        }
    }
    ASSERT_GT(sphere.size(), 500u);
    ASSERT_GT(plane.size(), 500u);
    const ShadingModel model = c.model;
    const PbrTerms terms = c.terms;
    PbrTerms singleScatterTerms = terms;
    singleScatterTerms.multiscatter = false;
    int restored = 0;  // white-metal channels the multiple-scattering lobe brought to 1
    double worst = 0.0;
    double worstNDotV = 0.0;
    double grazingDielectric = 0.0;
    int checked = 0;
    for (auto* group : {&sphere, &plane}) {
        std::sort(group->begin(), group->end(), [&](const Pixel* a, const Pixel* b) {
            return glm::dot(a->normal, viewDirection(*a)) < glm::dot(b->normal, viewDirection(*b));
        });
        const std::size_t step = std::max<std::size_t>(group->size() / 24, 1);
        for (std::size_t i = 0; i < group->size(); i += (i == 0 ? 1 : step)) {
            const Pixel& p = *(*group)[i];
            const double nDotV = glm::dot(p.normal, viewDirection(p));
            const Material& material = p.sphere ? metal_ : dielectric_;
            const glm::dvec3 want =
                reference::directionalAlbedo(model, reference::toReference(material), terms, nDotV)
                    .total();
            const glm::dvec3 singleScatter =
                terms.multiscatter
                    ? reference::directionalAlbedo(model, reference::toReference(material),
                                                   singleScatterTerms, nDotV)
                          .total()
                    : want;
            for (int ch = 0; ch < 3; ++ch) {
                const double error = std::abs(p.radiance[ch] - want[ch]);
                if (error > worst) {
                    worst = error;
                    worstNDotV = nDotV;
                }
                EXPECT_LE(error, kFurnaceTolerance)
                    << (p.sphere ? "metal" : "dielectric") << " pixel " << p.x << "," << p.y
                    << " n.v " << nDotV << " channel " << ch << ": gpu " << p.radiance[ch]
                    << ", directional albedo " << want[ch];
                // With the multiple-scattering lobe, a white metal loses nothing: where single
                // scattering reflects less than 1, the total is 1. (A masking term not
                // matched to the NDF can make it reflect more, e.g. 1.44 for GTR1 with
                // Schlick-GGX at grazing n.v; the lobe then restores nothing there, and the
                // total elsewhere is no longer exactly 1. The cases below avoid that.)
                if (terms.multiscatter && p.sphere && singleScatter[ch] < 1.0 - 1e-3) {
                    EXPECT_NEAR(p.radiance[ch], 1.0, kFurnaceTolerance)
                        << "white metal pixel " << p.x << "," << p.y << " n.v " << nDotV;
                    EXPECT_NEAR(want[ch], 1.0, 1e-3) << "reference, n.v " << nDotV;
                    ++restored;
                }
            }
            if (!p.sphere && i == 0) {
                grazingDielectric = p.radiance.x;
            }
            ++checked;
        }
    }
    std::printf(
        "%s: %d pixels, worst |gpu - albedo| %.2e at n.v %.3f; the dielectric at the "
        "most grazing pixel reflects %.3f\n",
        c.name, checked, worst, worstNDotV, grazingDielectric);
    RecordProperty("worst_error", std::to_string(worst));
    if (terms.multiscatter) {
        EXPECT_GT(restored, 30) << "too few white-metal pixels lose energy to single scattering";
    }
    // The specification's dielectric gains energy at grazing view (README): the environment
    // lighting shows it too, rather than hiding it.
    if (c.model == ShadingModel::Pbr && c.shininess >= 32.0f) {
        EXPECT_GT(grazingDielectric, 1.05);
    }
}

std::vector<FurnaceCase> furnaceCases() {
    std::vector<FurnaceCase> cases = {
        {"blinn_phong_shininess1", ShadingModel::BlinnPhong, 1},
        {"blinn_phong_shininess32", ShadingModel::BlinnPhong, 32},
        {"blinn_phong_shininess1000", ShadingModel::BlinnPhong, 1000},
        {"pbr_shininess1", ShadingModel::Pbr, 1},
        {"pbr_shininess32", ShadingModel::Pbr, 32},
        {"pbr_shininess1000", ShadingModel::Pbr, 1000},
        {"custom_default_shininess1", ShadingModel::PbrCustom, 1},
        {"custom_default_shininess1000", ShadingModel::PbrCustom, 1000},
        // Multiple-scattering compensation, from rough to fairly smooth, on every NDF.
        {"multiscatter_ggx_smith_ggx_shininess0",
         ShadingModel::PbrCustom,
         0,
         {Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Lambert, true}},
        {"multiscatter_ggx_cook_torrance_shininess32",
         ShadingModel::PbrCustom,
         32,
         {Ndf::Ggx, Masking::CookTorrance, DiffuseTerm::Lambert, true}},
        {"multiscatter_beckmann_cook_torrance_burley_shininess1",
         ShadingModel::PbrCustom,
         1,
         {Ndf::Beckmann, Masking::CookTorrance, DiffuseTerm::Burley, true}},
        {"multiscatter_blinn_phong_cook_torrance_shininess8",
         ShadingModel::PbrCustom,
         8,
         {Ndf::BlinnPhong, Masking::CookTorrance, DiffuseTerm::Lambert, true}},
        {"multiscatter_gtr1_cook_torrance_shininess32",
         ShadingModel::PbrCustom,
         32,
         {Ndf::Gtr1, Masking::CookTorrance, DiffuseTerm::Lambert, true}},
    };
    static const char* ndfs[] = {"blinn_phong", "beckmann", "ggx", "gtr1"};
    static const char* maskings[] = {"cook_torrance", "smith_ggx", "schlick_ggx"};
    static const char* diffuses[] = {"lambert", "burley"};
    static std::vector<std::string> names;
    names.reserve(24);
    for (std::uint32_t n = 0; n < 4; ++n) {
        for (std::uint32_t m = 0; m < 3; ++m) {
            for (std::uint32_t d = 0; d < 2; ++d) {
                names.push_back(std::string("custom_") + ndfs[n] + "_" + maskings[m] + "_" +
                                diffuses[d] + "_shininess32");
                cases.push_back({names.back().c_str(),
                                 ShadingModel::PbrCustom,
                                 32,
                                 {Ndf(n), Masking(m), DiffuseTerm(d)}});
            }
        }
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(EveryModelAndTerm, WhiteFurnace, ::testing::ValuesIn(furnaceCases()),
                         [](const auto& testCase) { return std::string(testCase.param.name); });

// ---- Ground truth: the full integral ------------------------------------------------------

// A studio-like environment of high contrast: a dim floor and walls, two large soft boxes of
// radiance 40 and a small hot spot of radiance 4000 (about 1e-3 sr).
EnvironmentMap highContrastMap() {
    EnvironmentMap map;
    map.texels.resize(std::size_t(kEnvironmentWidth) * kEnvironmentHeight);
    for (std::uint32_t j = 0; j < kEnvironmentHeight; ++j) {
        for (std::uint32_t i = 0; i < kEnvironmentWidth; ++i) {
            const double u = (i + 0.5) / kEnvironmentWidth;
            const double v = (j + 0.5) / kEnvironmentHeight;
            glm::vec3 value =
                v > 0.5 ? glm::vec3(0.05f, 0.04f, 0.03f) : glm::vec3(0.1f, 0.12f, 0.15f);
            if (v > 0.15 && v < 0.3 && u > 0.55 && u < 0.7) {
                value = glm::vec3(40.0f);
            }
            if (v > 0.3 && v < 0.45 && u > 0.1 && u < 0.2) {
                value = glm::vec3(30.0f, 34.0f, 40.0f);
            }
            const glm::dvec3 d = equirectDirection({u, v});
            if (glm::dot(d, glm::normalize(glm::dvec3(0.3, 0.8, 0.5))) > 0.9995) {
                value = glm::vec3(4000.0f, 3600.0f, 3000.0f);
            }
            map.texels[std::size_t(j) * kEnvironmentWidth + i] = glm::vec4(value, 1.0f);
        }
    }
    return map;
}

struct GroundTruthCase {
    const char* name;
    ShadingModel model;
    float shininess;
    PbrTerms terms{};
    bool sky = true;
};

void PrintTo(const GroundTruthCase& c, std::ostream* out) {
    *out << c.name;
}

class SplitSumError : public EnvironmentLighting,
                      public ::testing::WithParamInterface<GroundTruthCase> {};

// Loose: the split sum assumes n = v = r for the prefiltered radiance, interpolates between
// roughness levels and averages (1 - F) over the lobe, which shows with small bright sources
// on rough metals (the sun's reflection up to 3 times too bright where the true lobe is off
// the mirror direction). Measured errors are in the README's table; a wrong rotation, a
// missing term or a swapped map is off by far more than these bounds on the mean.
constexpr double kGroundTruthMeanBound = 0.35;
constexpr double kGroundTruthWorstBound = 3.0;

TEST_P(SplitSumError, MatchesTheFullEnvironmentIntegral) {
    const GroundTruthCase& c = GetParam();
    makeScene(c.shininess);
    const EnvironmentMap map =
        c.sky ? makeSky(EnvironmentSettings{}.sunDirection) : highContrastMap();
    constexpr float kRotation = 30.0f;
    const std::vector<Pixel> pixels = render(map, {c.model, View::Final, c.terms}, kRotation);
    const ShadingModel model = c.model;
    const PbrTerms terms = c.terms;
    // The mean of the channels at 12 pixels spread over the image (every k-th covered pixel).
    // Errors are relative to the reference, or to 5% of the pixels' mean reference where that
    // is larger: a dark pixel next to a bright source (the tail of a sharp lobe catching it)
    // is not judged by its own tiny value.
    constexpr std::size_t kPixels = 12;
    const std::size_t step = pixels.size() / kPixels;
    std::vector<double> got;
    std::vector<double> want;
    std::vector<const Pixel*> sampled;
    for (std::size_t i = step / 2; i < pixels.size() && sampled.size() < kPixels; i += step) {
        const Pixel& p = pixels[i];
        const Material& material = p.sphere ? metal_ : dielectric_;
        const glm::dvec3 exact = reference::environmentReference(
            model, reference::toReference(material), terms, p.normal, viewDirection(p), map,
            kRotation, 1.0, std::uint32_t(i + 1));
        want.push_back((exact.x + exact.y + exact.z) / 3.0);
        got.push_back((p.radiance.x + p.radiance.y + p.radiance.z) / 3.0);
        sampled.push_back(&p);
    }
    double meanReference = 0.0;
    for (const double value : want) {
        meanReference += value / double(want.size());
    }
    double sum = 0.0;
    double worst = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < sampled.size(); ++k) {
        const Pixel& p = *sampled[k];
        const double reference = want[k];
        const double error =
            std::abs(got[k] - reference) / std::max(reference, 0.05 * meanReference);
        std::printf("  %s pixel %u,%u n.v %.3f: split sum %.4f, reference %.4f\n",
                    p.sphere ? "metal" : "dielectric", p.x, p.y,
                    glm::dot(p.normal, viewDirection(p)), got[k], reference);
        sum += error;
        worst = std::max(worst, error);
        ++count;
    }
    const double mean = sum / count;
    std::printf("%s (%s): %d pixels, mean relative error %.3f, worst %.3f\n", c.name,
                c.sky ? "sky" : "high contrast", count, mean, worst);
    RecordProperty("mean_relative_error", std::to_string(mean));
    RecordProperty("worst_relative_error", std::to_string(worst));
    EXPECT_LT(mean, kGroundTruthMeanBound);
    EXPECT_LT(worst, kGroundTruthWorstBound);
}

const GroundTruthCase kGroundTruthCases[] = {
    {"blinn_phong_shininess32_sky", ShadingModel::BlinnPhong, 32},
    {"pbr_shininess8_sky", ShadingModel::Pbr, 8},
    {"custom_ggx_smith_burley_shininess32_sky",
     ShadingModel::PbrCustom,
     32,
     {Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Burley}},
    {"custom_ggx_smith_multiscatter_shininess2_sky",
     ShadingModel::PbrCustom,
     2,
     {Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Lambert, true}},
    {"pbr_shininess8_studio", ShadingModel::Pbr, 8, {}, false},
    {"pbr_shininess256_studio", ShadingModel::Pbr, 256, {}, false},
    {"custom_beckmann_schlick_shininess32_studio",
     ShadingModel::PbrCustom,
     32,
     {Ndf::Beckmann, Masking::SchlickGgx, DiffuseTerm::Lambert},
     false},
};

INSTANTIATE_TEST_SUITE_P(SkyAndStudio, SplitSumError, ::testing::ValuesIn(kGroundTruthCases),
                         [](const auto& testCase) { return std::string(testCase.param.name); });

// ---- Skybox and the default ----------------------------------------------------------------

TEST_F(EnvironmentLighting, SkyboxShowsTheMapWhereNothingIsDrawn) {
    makeScene(32.0f);
    const EnvironmentMap map = highContrastMap();
    renderer_->renderer().setEnvironment(map);
    constexpr float kRotation = 75.0f;
    constexpr float kIntensity = 0.5f;
    FrameInput input = makeInput(camera_, 1.0f, {}, {ShadingModel::Pbr, View::Final, {}});
    input.environmentLit = true;
    input.environmentRotationDegrees = kRotation;
    input.environmentIntensity = kIntensity;
    input.skybox = true;
    input.background = {0.3f, 0.2f, 0.1f};
    const FrameImages withSky = renderer_->render(input);
    input.skybox = false;
    const FrameImages withoutSky = renderer_->render(input);
    const glm::mat4 inverse = glm::inverse(input.viewProjection);
    int checked = 0;
    for (std::uint32_t y = 0; y < kSize; ++y) {
        for (std::uint32_t x = 0; x < kSize; ++x) {
            if (covered(withSky, x, y)) {
                continue;
            }
            const glm::vec2 ndc{(x + 0.5f) / kSize * 2.0f - 1.0f, 1.0f - (y + 0.5f) / kSize * 2.0f};
            const glm::vec4 point = inverse * glm::vec4(ndc, 0.5f, 1.0f);
            const glm::dvec3 direction = glm::normalize(glm::dvec3(glm::vec3(point) / point.w) -
                                                        glm::dvec3(camera_.position));
            const glm::dvec3 want =
                double(kIntensity) * sampleBilinear(map, toMapFrame(direction, kRotation));
            const glm::vec4 got = linearAt(withSky, x, y);
            for (int ch = 0; ch < 3; ++ch) {
                // Texel boundaries of a high-contrast map: the GPU's 8-bit filter weights.
                EXPECT_NEAR(
                    got[ch], want[ch],
                    0.02 + 0.02 * want[ch] + 0.01 * 4000 * kIntensity * (want[ch] > 100 ? 1 : 0))
                    << "pixel " << x << "," << y;
            }
            EXPECT_EQ(linearAt(withoutSky, x, y), glm::vec4(0.3f, 0.2f, 0.1f, 0.0f));
            ++checked;
        }
    }
    EXPECT_GT(checked, 300);
}

// Set but not asked for (FrameInput::environmentLit false), the environment changes nothing:
// the constant ambient stays, bit for bit.
TEST_F(EnvironmentLighting, UnlitFramesKeepTheConstantAmbient) {
    makeScene(32.0f);
    // The input refers to the lights: they must outlive it.
    const std::vector<PointLight> lights = {{{2.0f, 4.0f, 3.0f}, {1.0f, 0.9f, 0.8f}}};
    FrameInput input =
        makeInput(camera_, 1.0f, lights, {ShadingModel::Pbr, View::Final, {}}, glm::vec3(0.05f));
    const FrameImages before = renderer_->render(input);
    renderer_->renderer().setEnvironment(highContrastMap());
    const FrameImages after = renderer_->render(input);
    EXPECT_EQ(before.linear, after.linear);
}

// ---- Textured materials ------------------------------------------------------------------

// A quad facing the camera whose base colour comes from a 1 x 1 map (linear texel), and, if
// `occluded`, its occlusion from another (strength 1).
Scene texturedQuad(const Material& material, bool occluded) {
    Scene scene;
    scene.name = "textured quad";
    Material m = material;
    m.baseColor.texture = addTexture(scene, makeImage(1, 1, {{64, 128, 255, 255}}, "base colour"),
                                     false, nearestSampler());
    if (occluded) {
        m.occlusionMap.texture = addTexture(scene, makeImage(1, 1, {{128, 0, 0, 255}}, "occlusion"),
                                            false, nearestSampler());
        m.occlusionStrength = 1.0f;
    }
    scene.materials = {m};
    addQuad(scene, {});
    return scene;
}

// The environment term shades the material inputs after texturing, and the occlusion map
// multiplies its diffuse part (as it does the constant ambient), not its specular part.
TEST_F(EnvironmentLighting, TexturedInputsLightAndOcclusionDimsOnlyTheDiffusePart) {
    camera_ = makeCamera({0.0f, 0.0f, 3.2f}, {0.0f, 0.0f, 0.0f}, 45.0f);
    const glm::dvec3 texel = glm::dvec3(64.0, 128.0, 255.0) / 255.0;
    const double occlusion = 128.0 / 255.0;  // 1 + strength (texel - 1)
    const auto render = [&](const Material& material, bool occluded, ShadingModel model) {
        scene_ = texturedQuad(material, occluded);
        renderer_ = std::make_unique<HeadlessRenderer>(context(), scene_, VkExtent2D{kSize, kSize});
        std::vector<Pixel> pixels =
            EnvironmentLighting::render(uniformMap(1.0f), {model, View::Final, {}});
        EXPECT_GT(pixels.size(), kSize * kSize / 4);
        return pixels;
    };
    // Blinn-Phong without specular colour: o c_diff times the irradiance, which is 1.
    Material matte = whiteMaterial("matte", 0.0f, 32.0f);
    matte.specular = glm::vec3(0.0f);
    for (const bool occluded : {false, true}) {
        const glm::dvec3 want = texel * (occluded ? occlusion : 1.0);
        for (const Pixel& p : render(matte, occluded, ShadingModel::BlinnPhong)) {
            for (int ch = 0; ch < 3; ++ch) {
                ASSERT_NEAR(p.radiance[ch], want[ch], 1e-3)
                    << "pixel " << p.x << "," << p.y << (occluded ? " occluded" : "");
            }
        }
    }
    // A metal (pbr, M = 1) has no diffuse part: its occlusion map changes nothing. Its F0 is
    // the texel, so the blue channel reflects more than the red.
    const Material metal = whiteMaterial("metal", 1.0f, 32.0f);
    const std::vector<Pixel> open = render(metal, false, ShadingModel::Pbr);
    const std::vector<Pixel> occludedMetal = render(metal, true, ShadingModel::Pbr);
    ASSERT_EQ(open.size(), occludedMetal.size());
    for (std::size_t i = 0; i < open.size(); ++i) {
        EXPECT_GT(open[i].radiance.b, open[i].radiance.r + 0.2);
        for (int ch = 0; ch < 3; ++ch) {
            ASSERT_NEAR(occludedMetal[i].radiance[ch], open[i].radiance[ch], 1e-6)
                << "pixel " << open[i].x << "," << open[i].y;
        }
    }
    // A dielectric's diffuse part is dimmed: less light, but more than its specular alone.
    const Material plastic = whiteMaterial("plastic", 0.0f, 32.0f);
    const std::vector<Pixel> lit = render(plastic, false, ShadingModel::Pbr);
    const std::vector<Pixel> dimmed = render(plastic, true, ShadingModel::Pbr);
    ASSERT_EQ(lit.size(), dimmed.size());
    for (std::size_t i = 0; i < lit.size(); ++i) {
        EXPECT_LT(dimmed[i].radiance.b, lit[i].radiance.b - 0.1);
        EXPECT_GT(dimmed[i].radiance.b, occlusion * lit[i].radiance.b);
    }
}

}  // namespace
}  // namespace shadelab::testing
