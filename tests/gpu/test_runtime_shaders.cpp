// Shaders compiled at run time (--shader-dir) on the GPU: the checkout's shaders render what
// the embedded SPIR-V renders and match the reference; shaders replaced between frames,
// with frames in flight, take effect at once and stay validation clean, the environment's
// compute shaders included (what they computed is computed again).
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "gpu_fixture.hpp"
#include "reference_compare.hpp"
#include "render/shader_compiler.hpp"
#include "scene/environment.hpp"
#include "shared/gpu_types.h"
#include "test_scenes.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 96;
constexpr std::uint32_t kHeight = 72;
// The tolerance of test_shading_models.cpp, which says why.
constexpr Tolerance kTolerance{2e-5, 2e-3};

const std::filesystem::path kShaders = std::filesystem::path(SHADELAB_SOURCE_DIR) / "shaders";

class RuntimeShaders : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        material_.diffuse = {0.8f, 0.35f, 0.2f};
        material_.specular = {0.5f, 0.45f, 0.4f};
        material_.shininess = 32.0f;
        material_.metalness = 0.5f;
        scene_ = makeSphereAndPlane({}, material_, material_);
    }
    FrameInput input(ShadingModel model, PbrTerms terms = {}) const {
        return makeInput(camera_, float(kWidth) / kHeight, lights_, {model, View::Final, terms},
                         {0.05f, 0.06f, 0.07f});
    }

    Material material_;
    Scene scene_;
    FlyCamera camera_ = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    std::vector<PointLight> lights_ = {{{2.5f, 4.0f, 3.5f}, {1.0f, 0.9f, 0.8f}},
                                       {{-3.0f, 2.5f, 1.0f}, {0.3f, 0.5f, 1.0f}}};
};

TEST_F(RuntimeShaders, TheCheckoutsShadersRenderTheEmbeddedImage) {
    HeadlessRenderer embedded(context(), scene_, {kWidth, kHeight});
    HeadlessRenderer compiled(context(), scene_, {kWidth, kHeight}, HdrPrecision::Float32,
                              compileShaderDirectory(kShaders));
    for (const ShadingModel model : {ShadingModel::BlinnPhong, ShadingModel::Pbr}) {
        const FrameImages a = embedded.render(input(model));
        const FrameImages b = compiled.render(input(model));
        EXPECT_EQ(a.linear, b.linear);  // bit for bit
        EXPECT_EQ(a.display, b.display);
    }
}

TEST_F(RuntimeShaders, CompiledShadersMatchTheReference) {
    HeadlessRenderer renderer(context(), scene_, {kWidth, kHeight}, HdrPrecision::Float32,
                              compileShaderDirectory(kShaders));
    PbrTerms terms;
    terms.ndf = Ndf::Beckmann;
    terms.masking = Masking::SmithGgx;
    terms.diffuse = DiffuseTerm::Burley;
    const FrameInput frame = input(ShadingModel::PbrCustom, terms);
    reference::SceneLighting lighting;
    lighting.camera = glm::dvec3(frame.cameraPosition);
    lighting.ambient = glm::dvec3(frame.ambient);
    for (const PointLight& light : frame.lights) {
        lighting.lights.push_back({glm::dvec3(light.position), glm::dvec3(light.color)});
    }
    const Comparison result = compareWithReference(
        renderer, frame, View::Final,
        [&](const reference::ShadingPoint& point) {
            return reference::shade(ShadingModel::PbrCustom, reference::toReference(material_),
                                    terms, point, lighting);
        },
        kTolerance);
    EXPECT_GT(result.pixels, 2000);
    EXPECT_EQ(result.failures, 0) << describe(result);
}

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

using ShaderReplacements = std::vector<std::pair<shaders::ShaderId, std::vector<std::uint32_t>>>;

// The rows of PBR.frag: the plain one and the constant-texture-index variant (the renderer
// uses one of them, whichever the device needs).
const std::array kPbrFragmentRows = {
    shaders::shaderId("PBR.frag"), shaders::shaderId("PBR.frag", shaders::kConstantTextureIndices)};

// Every row of PBR.frag compiled from its source with the final radiance replaced by a
// constant colour.
ShaderReplacements constantPbrFragment(const std::filesystem::path& folder) {
    std::string text = readText(kShaders / "PBR.frag");
    const std::string final = "outColor = vec4(radiance, outputAlpha(f));";
    const std::size_t at = text.find(final);
    EXPECT_NE(at, std::string::npos);
    text.replace(at, final.size(), "outColor = vec4(0.25, 0.5, 0.75, 1.0);");
    std::filesystem::copy(kShaders, folder,
                          std::filesystem::copy_options::recursive |
                              std::filesystem::copy_options::overwrite_existing);
    std::ofstream(folder / "PBR.frag", std::ios::binary | std::ios::trunc) << text;
    ShaderReplacements replacements;
    for (const shaders::ShaderId id : kPbrFragmentRows) {
        ShaderCompilation compilation = compileShader(folder, id);
        EXPECT_TRUE(compilation.ok());
        replacements.emplace_back(id, std::move(compilation.spirv));
    }
    return replacements;
}

// The embedded code of every row of PBR.frag.
ShaderReplacements embeddedPbrFragment() {
    ShaderReplacements replacements;
    for (const shaders::ShaderId id : kPbrFragmentRows) {
        replacements.emplace_back(id, embeddedShaderCode()[id.index]);
    }
    return replacements;
}

TEST_F(RuntimeShaders, ReplacedShadersTakeEffectBetweenFramesInFlight) {
    const auto folder = std::filesystem::path(::testing::TempDir()) / "shadelab_runtime_shaders";
    std::filesystem::remove_all(folder);
    const ShaderReplacements constant = constantPbrFragment(folder);
    const ShaderReplacements original = embeddedPbrFragment();

    HeadlessRenderer renderer(context(), scene_, {kWidth, kHeight});
    const FrameInput pbr = input(ShadingModel::Pbr);
    const FrameImages before = renderer.render(pbr);
    // Swap in the middle of a run, while the previous frame may still be on the GPU (the
    // light markers' pipeline is rebuilt as well, which its frame uses).
    FrameInput withMarkers = pbr;
    withMarkers.lightMarkers = true;
    const FrameImages swapped = renderer.render(
        [&](int frame) {
            if (frame == 3) {
                ShaderReplacements replacements = constant;
                replacements.emplace_back(
                    shaders::shaderId("light_marker.frag"),
                    embeddedShaderCode()[shaders::shaderId("light_marker.frag").index]);
                renderer.renderer().replaceShaders(replacements);
            }
            return withMarkers;
        },
        6);
    int constantPixels = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            const glm::vec4 value = linearAt(swapped, x, y);
            constantPixels += value == glm::vec4(0.25f, 0.5f, 0.75f, 1.0f);
        }
    }
    EXPECT_GT(constantPixels, int(kWidth * kHeight / 4));

    // Blinn-Phong has modules of its own: unaffected.
    HeadlessRenderer fresh(context(), scene_, {kWidth, kHeight});
    EXPECT_EQ(renderer.render(input(ShadingModel::BlinnPhong)).linear,
              fresh.render(input(ShadingModel::BlinnPhong)).linear);

    renderer.renderer().replaceShaders(original);
    EXPECT_EQ(renderer.render(pbr).linear, before.linear);
}

// A compute shader of the environment compiled from a copy of the checkout's shaders in
// `folder`, with each of `stores` (the values it writes) replaced by black.
std::vector<std::uint32_t> blackComputeShader(const std::filesystem::path& folder,
                                              shaders::ShaderId id,
                                              const std::vector<std::string>& stores) {
    const std::string file(id.info().file);
    std::string text = readText(kShaders / file);
    for (const std::string& store : stores) {
        const std::size_t at = text.find(store);
        EXPECT_NE(at, std::string::npos) << file << ": " << store;
        if (at != std::string::npos) {
            text.replace(at, store.size(), "vec4(0.0, 0.0, 0.0, 1.0)");
        }
    }
    std::filesystem::copy(kShaders, folder,
                          std::filesystem::copy_options::recursive |
                              std::filesystem::copy_options::overwrite_existing);
    std::ofstream(folder / file, std::ios::binary | std::ios::trunc) << text;
    ShaderCompilation compilation = compileShader(folder, id);
    EXPECT_TRUE(compilation.ok());
    return std::move(compilation.spirv);
}

TEST_F(RuntimeShaders, ReplacedEnvironmentShadersRecomputeTheirImages) {
    const auto folder = std::filesystem::path(::testing::TempDir()) / "shadelab_compute_shaders";
    std::filesystem::remove_all(folder);
    const shaders::ShaderId irradiance = shaders::shaderId("environment_irradiance.comp");
    const shaders::ShaderId prefilter = shaders::shaderId("environment_prefilter.comp");
    const std::vector<std::uint32_t> blackIrradiance =
        blackComputeShader(folder, irradiance, {"vec4(sum / weight, 1.0)"});
    const std::vector<std::uint32_t> blackPrefilter =
        blackComputeShader(folder, prefilter,
                           {"vec4(textureLod(source, uv, float(pc.size.w)).rgb, 1.0)",
                            "vec4(weight > 0.0 ? sum / weight : vec3(0.0), 1.0)"});

    HeadlessRenderer renderer(context(), scene_, {kWidth, kHeight});
    renderer.renderer().setEnvironment(makeSky(glm::normalize(glm::vec3(0.3f, 0.8f, 0.4f))));
    // Lit by the environment only: with its irradiance and prefiltered radiance black, every
    // surface is black.
    FrameInput lit =
        makeInput(camera_, float(kWidth) / kHeight, {}, {ShadingModel::Pbr, View::Final, {}});
    lit.environmentLit = true;
    const FrameImages before = renderer.render(lit);
    const auto brightness = [](const FrameImages& images) {
        double sum = 0.0;
        for (std::uint32_t y = 0; y < kHeight; ++y) {
            for (std::uint32_t x = 0; x < kWidth; ++x) {
                if (covered(images, x, y)) {
                    const glm::vec4 value = linearAt(images, x, y);
                    sum += double(value.r) + value.g + value.b;
                }
            }
        }
        return sum;
    };
    ASSERT_GT(brightness(before), 1.0);

    renderer.renderer().replaceShaders(
        {{irradiance, blackIrradiance}, {prefilter, blackPrefilter}});
    EXPECT_EQ(brightness(renderer.render(lit)), 0.0);

    const ShaderCode embedded = embeddedShaderCode();
    renderer.renderer().replaceShaders(
        {{irradiance, embedded[irradiance.index]}, {prefilter, embedded[prefilter.index]}});
    EXPECT_EQ(renderer.render(lit).linear, before.linear);
}

}  // namespace
}  // namespace shadelab::testing
