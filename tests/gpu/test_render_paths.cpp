// The deferred render path against the forward one (README, "Render paths"): the same image
// from the same scene, input and views, up to the rounding of interpolating triangles in a
// compute shader instead of the rasteriser; blended draws and light markers over it; the
// alpha test in its visibility pass; and how a frame's path is chosen.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "app/session.hpp"
#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "render/msaa.hpp"
#include "scene/environment.hpp"
#include "test_scenes.hpp"
#include "util/errors.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 160;
constexpr std::uint32_t kHeight = 120;

struct Difference {
    int coverageMismatches = 0;  // pixels covered by geometry in one image only
    int outOfTolerance = 0;      // channels beyond the tolerance
    double worstRelative = 0.0;  // |deferred - forward| / max(|forward|, 0.01)
};

// Channel by channel, relative to the forward value (absolute below 0.01).
Difference compare(const FrameImages& forward, const FrameImages& deferred, double tolerance) {
    Difference d;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            d.coverageMismatches += covered(forward, x, y) != covered(deferred, x, y);
            const glm::vec4 a = linearAt(forward, x, y);
            const glm::vec4 b = linearAt(deferred, x, y);
            for (int c = 0; c < 4; ++c) {
                const double relative =
                    std::abs(double(b[c]) - a[c]) / std::max(std::abs(double(a[c])), 0.01);
                d.worstRelative = std::max(d.worstRelative, relative);
                d.outOfTolerance += relative > tolerance;
            }
        }
    }
    return d;
}

// The tolerance of the comparison: the rasteriser snaps vertices to its sub-pixel grid (8
// bits on lavapipe), which moves the interpolated position by up to ~1/500 of a pixel's
// footprint; the sharpest highlights (alpha_p in the thousands) turn that into relative
// changes of a few 1e-3. Most pixels agree exactly.
constexpr double kTolerance = 1e-2;
// With MSAA, a triangle that covers some of a pixel's samples but not its centre is shaded
// at the centre all the same, both paths extrapolating its vertices there; for the thin
// triangles at a sphere's outline that multiplies the two interpolations' rounding
// differences. Pixels of one triangle are the 1x values (compared above at kTolerance).
constexpr double kMsaaTolerance = 5e-2;

// Whether the device can render 4x MSAA on both paths: the HDR target and the visibility image.
bool hasDeferredMsaa(const vk::Context& context) {
    const auto counts =
        supportedSampleCounts(context, HdrPrecision::Float32, Renderer::kDepthFormat);
    return std::find(counts.begin(), counts.end(), 4u) != counts.end() &&
           supportsVisibilitySamples(context, Renderer::kVisibilityFormat, 4);
}

// A sphere on a plane behind a blended glass quad, lit by two lights, with light markers.
const Material kSphereMaterial = [] {
    Material sphere;
    sphere.name = "sphere";
    sphere.diffuse = {0.7f, 0.3f, 0.2f};
    sphere.shininess = 48.0f;
    return sphere;
}();

Scene makeSphereBehindGlass() {
    Material glass = kSphereMaterial;
    glass.name = "glass";
    glass.diffuse = {0.2f, 0.5f, 0.9f};
    glass.opacity = 0.4f;
    glass.alphaMode = AlphaMode::Blend;
    Scene scene = makeSphereAndPlane({}, kSphereMaterial, kSphereMaterial);
    addQuad(scene, {{-0.8f, 0.2f}, {0.8f, 1.6f}, 1.3f});
    scene.materials.push_back(glass);
    scene.draws.back().materialIndex = 2;
    return scene;
}

// Its lights (both with markers) and camera.
const std::vector<PointLight> kGlassLights = {{{2.5f, 4.0f, 3.5f}, {1.0f, 0.9f, 0.8f}},
                                              {{-2.0f, 1.0f, 2.0f}, {0.2f, 0.3f, 1.0f}}};
FrameInput glassSceneInput() {
    const FlyCamera camera = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    FrameInput input = makeInput(camera, float(kWidth) / kHeight, kGlassLights,
                                 {ShadingModel::Pbr, View::Final, {}}, glm::vec3(0.03f));
    input.lightMarkers = true;
    return input;
}

// An alpha-masked sphere whose opacity is below the cutoff (every fragment discarded) over
// an alpha-masked plane above it, and the frame that shows both.
Scene makeCutSphereOverKeptPlane() {
    Material kept;
    kept.name = "kept";
    kept.diffuse = {0.8f, 0.8f, 0.8f};
    kept.alphaMode = AlphaMode::Mask;
    kept.opacity = 0.6f;  // above the cutoff of 0.5
    Material cut = kept;
    cut.name = "cut";
    cut.opacity = 0.3f;  // below it: every fragment discarded
    return makeSphereAndPlane({}, cut, kept);
}

const std::vector<PointLight> kMaskedSceneLights = {{{2.5f, 4.0f, 3.5f}, {1.0f, 1.0f, 1.0f}}};
FrameInput maskedSceneInput() {
    const FlyCamera camera = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    return makeInput(camera, float(kWidth) / kHeight, kMaskedSceneLights,
                     {ShadingModel::BlinnPhong, View::Final, {}});
}

class RenderPaths : public GpuTest {
  protected:
    FrameImages render(HeadlessRenderer& renderer, FrameInput input, RenderPath path) {
        input.path = path;
        // These tests are the compute shading's; the fragment stage's are below.
        input.deferredShading = DeferredShading::Compute;
        FrameImages images = renderer.render(input);
        EXPECT_EQ(renderer.renderer().lastPath(), path);
        return images;
    }

    void expectSameImage(HeadlessRenderer& renderer, const FrameInput& input,
                         const std::string& what) {
        const FrameImages forward = render(renderer, input, RenderPath::Forward);
        const FrameImages deferred = render(renderer, input, RenderPath::Deferred);
        const bool msaa = renderer.renderer().sampleCount() > 1;
        const Difference d = compare(forward, deferred, msaa ? kMsaaTolerance : kTolerance);
        EXPECT_EQ(d.coverageMismatches, 0) << what;
        EXPECT_EQ(d.outOfTolerance, 0) << what << ": worst relative " << d.worstRelative;
        if (msaa) {
            // Beyond kTolerance only where triangles meet inside a pixel: a few channels.
            const int loose = compare(forward, deferred, kTolerance).outOfTolerance;
            EXPECT_LE(loose, int(kWidth * kHeight * 4 / 1000)) << what;
        }
        std::printf("%s: worst relative difference %.3g\n", what.c_str(), d.worstRelative);
    }
};

TEST_F(RenderPaths, TheMaterialTestLooksTheSameOnBothPaths) {
    SceneOptions options;
    options.lightCount = 4;
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight});
    session.setTime(1.25);
    for (const ShadingModel model :
         {ShadingModel::BlinnPhong, ShadingModel::Pbr, ShadingModel::PbrCustom}) {
        for (const View view : {View::Final, View::Normal, View::Position, View::Specular,
                                View::Diffuse, View::Tangent, View::Uv}) {
            FrameInput input = session.frameInput(float(kWidth) / kHeight);
            input.shading = {model, view, {}};
            expectSameImage(renderer, input,
                            std::string(rowOf(model).name) + " " + std::string(rowOf(view).name));
        }
    }
    // A split view: each part is its own dispatch, with its own pipeline.
    FrameInput split = session.frameInput(float(kWidth) / kHeight);
    split.shading = {ShadingModel::BlinnPhong, View::Final, {}};
    split.splitRight = ShadingConfig{ShadingModel::PbrCustom,
                                     View::Final,
                                     {Ndf::Beckmann, Masking::SmithGgx, DiffuseTerm::Burley}};
    split.splitPosition = 0.37f;
    expectSameImage(renderer, split, "split view");
}

TEST_F(RenderPaths, BlendedMaterialsAndLightMarkersAreDrawnOverTheShadedImage) {
    const Scene scene = makeSphereBehindGlass();
    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const FrameInput input = glassSceneInput();
    expectSameImage(renderer, input, "blended quad and light markers");

    // The glass is really there: without it, the image differs where it is.
    Scene opaqueOnly = makeSphereAndPlane({}, kSphereMaterial, kSphereMaterial);
    HeadlessRenderer withoutGlass(context(), opaqueOnly, {kWidth, kHeight});
    const FrameImages with = render(renderer, input, RenderPath::Deferred);
    const FrameImages without = render(withoutGlass, input, RenderPath::Deferred);
    EXPECT_GT(compare(without, with, kTolerance).outOfTolerance, 1000);
}

// With MSAA the compute pass shades each triangle among a pixel's samples once and averages
// them by coverage, as the forward path's resolve does: the same image, edges included, and
// with the output fused into the compute pass.
TEST_F(RenderPaths, WithMsaaBothPathsShowTheSameImageEdgesIncluded) {
    if (!hasDeferredMsaa(context())) {
        GTEST_SKIP() << "the device has no 4x MSAA for the HDR target or the visibility image";
    }
    SceneOptions options;
    options.lightCount = 3;
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight}, HdrPrecision::Float32,
                              embeddedShaderCode(), 4);
    session.setTime(0.75);
    int edgePixels = 0;
    for (const auto& [shading, what] :
         {std::pair{ShadingConfig{ShadingModel::Pbr, View::Final, {}}, "pbr final"},
          std::pair{ShadingConfig{ShadingModel::BlinnPhong, View::Normal, {}}, "normal view"},
          std::pair{ShadingConfig{ShadingModel::PbrCustom,
                                  View::Final,
                                  {Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Burley}},
                    "pbr-custom final"}}) {
        FrameInput input = session.frameInput(float(kWidth) / kHeight);
        input.shading = shading;
        expectSameImage(renderer, input, std::string("4x MSAA ") + what);
        EXPECT_TRUE(renderer.renderer().lastOutputFused());
    }
    FrameInput split = session.frameInput(float(kWidth) / kHeight);
    split.shading = {ShadingModel::BlinnPhong, View::Final, {}};
    split.splitRight = ShadingConfig{ShadingModel::Pbr, View::Final, {}};
    split.splitPosition = 0.45f;
    expectSameImage(renderer, split, "4x MSAA split view");
    // The images are anti-aliased: pixels on the spheres' outlines are partly covered.
    const FrameImages deferred = render(renderer, split, RenderPath::Deferred);
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            const float coverage = linearAt(deferred, x, y).a;
            edgePixels += coverage > 0.0f && coverage < 1.0f;
        }
    }
    EXPECT_GT(edgePixels, 50);
    // The fused output against the output pass, as at one sample.
    split.fusedOutput = FusedOutput::Off;
    const FrameImages separate = render(renderer, split, RenderPath::Deferred);
    EXPECT_FALSE(renderer.renderer().lastOutputFused());
    EXPECT_EQ(separate.linear, deferred.linear);
    int worst = 0;
    for (std::size_t i = 0; i < deferred.display.size(); ++i) {
        worst = std::max(worst, std::abs(int(deferred.display[i]) - int(separate.display[i])));
    }
    EXPECT_LE(worst, 1);
}

// An environment at 4x: its light in every pixel's shading, and its skybox in the samples
// that no geometry covers, where edge pixels blend it with the scene.
TEST_F(RenderPaths, WithMsaaAnEnvironmentAndItsSkyboxLookTheSameOnBothPaths) {
    if (!hasDeferredMsaa(context())) {
        GTEST_SKIP() << "the device has no 4x MSAA for the HDR target or the visibility image";
    }
    SceneOptions options;
    options.lightCount = 2;
    options.environment.kind = EnvironmentKind::Sky;
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight}, HdrPrecision::Float32,
                              embeddedShaderCode(), 4);
    renderer.renderer().setEnvironment(buildEnvironmentMap(session.environment()));
    FrameInput input = session.frameInput(float(kWidth) / kHeight);
    ASSERT_TRUE(input.environmentLit);
    input.skybox = true;
    for (const ShadingModel model : {ShadingModel::Pbr, ShadingModel::BlinnPhong}) {
        input.shading = {model, View::Final, {}};
        expectSameImage(
            renderer, input,
            std::string("4x MSAA, ") + std::string(rowOf(model).name) + " under the sky");
    }
    // The sky is there: pixels without geometry show it, not the background colour.
    const FrameImages deferred = render(renderer, input, RenderPath::Deferred);
    int sky = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            const glm::vec4 pixel = linearAt(deferred, x, y);
            sky += pixel.a == 0.0f && glm::vec3(pixel) != input.background;
        }
    }
    EXPECT_GT(sky, int(kWidth * kHeight / 10));
}

// Where the scene has no blended draws, the visibility pass draws the light markers too (their
// IDs), and the compute pass colours them: the forward path's image, at 1x and with MSAA, and
// nothing is drawn over the compute pass's result, so the output stays fused.
TEST_F(RenderPaths, LightMarkersAreDrawnByTheVisibilityPassWithoutBlendedDraws) {
    SceneOptions options;
    options.lightCount = 6;
    Session session(options);
    session.setTime(0.3);
    std::vector<std::uint32_t> sampleCounts = {1};
    if (hasDeferredMsaa(context())) {
        sampleCounts.push_back(4);
    }
    for (const std::uint32_t samples : sampleCounts) {
        HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight},
                                  HdrPrecision::Float32, embeddedShaderCode(), samples);
        FrameInput input = session.frameInput(float(kWidth) / kHeight);
        input.shading = {ShadingModel::Pbr, View::Final, {}};
        input.lightMarkers = false;
        const FrameImages without = render(renderer, input, RenderPath::Deferred);
        input.lightMarkers = true;
        expectSameImage(renderer, input, std::to_string(samples) + "x light markers");
        EXPECT_TRUE(renderer.renderer().lastOutputFused());
        // The markers are there: some hundred pixels of six discs of radius 5.
        const FrameImages with = render(renderer, input, RenderPath::Deferred);
        EXPECT_GT(compare(without, with, kTolerance).outOfTolerance, 100);
        // A debug view shows them too, as the forward path does.
        input.shading.view = View::Normal;
        expectSameImage(renderer, input, std::to_string(samples) + "x markers over a view");
    }
}

// The largest difference, in 8-bit levels, between two display images.
int worstDisplayLevels(const FrameImages& a, const FrameImages& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.display.size(); ++i) {
        worst = std::max(worst, std::abs(int(a.display[i]) - int(b.display[i])));
    }
    return worst;
}

TEST_F(RenderPaths, AFusedOutputShowsWhatTheOutputPassWould) {
    SceneOptions options;
    options.lightCount = 3;
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight});
    session.setTime(0.5);
    FrameInput input = session.frameInput(float(kWidth) / kHeight);
    input.path = RenderPath::Deferred;
    input.deferredShading = DeferredShading::Compute;
    // Every display operation of the output pass: exposure, a tone mapper, the divider.
    input.shading = {ShadingModel::Pbr, View::Final, {}};
    input.splitRight = ShadingConfig{ShadingModel::BlinnPhong, View::Final, {}};
    input.splitPosition = 0.4f;
    for (const ToneMapper mapper : {ToneMapper::Clamp, ToneMapper::Aces, ToneMapper::PbrNeutral}) {
        input.display = {1.5f, mapper};
        input.fusedOutput = FusedOutput::Off;
        const FrameImages separate = renderer.render(input);
        EXPECT_FALSE(renderer.renderer().lastOutputFused());
        input.fusedOutput = FusedOutput::Auto;
        const FrameImages fused = renderer.render(input);
        EXPECT_TRUE(renderer.renderer().lastOutputFused());
        // The same radiance; the display values apart only by the sRGB encoding's rounding
        // (the hardware's for the separate pass into the sRGB target, the shader's here).
        EXPECT_EQ(fused.linear, separate.linear);
        EXPECT_LE(worstDisplayLevels(fused, separate), 1) << int(mapper);
        // The divider is there: two white columns left of the split.
        const int divider = int(std::lround(0.4f * kWidth));
        for (const int x : {divider - 1, divider}) {
            const std::uint8_t* pixel = &fused.display[(std::size_t(kHeight / 2) * kWidth + x) * 4];
            EXPECT_EQ(pixel[0] + pixel[1] + pixel[2], 3 * 255) << "column " << x;
        }
    }
    // Light markers are drawn by the visibility pass where the scene has no blended draws:
    // such frames fuse too (RenderPaths.LightMarkers... compares them with the forward path).
    input.lightMarkers = true;
    renderer.render(input);
    EXPECT_EQ(renderer.renderer().lastPath(), RenderPath::Deferred);
    EXPECT_TRUE(renderer.renderer().lastOutputFused());
    // Forward frames always run it.
    input.lightMarkers = false;
    input.path = RenderPath::Forward;
    renderer.render(input);
    EXPECT_FALSE(renderer.renderer().lastOutputFused());
}

TEST_F(RenderPaths, AlphaMaskedMaterialsAreTestedInTheVisibilityPass) {
    const Scene scene = makeCutSphereOverKeptPlane();
    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const FrameInput input = maskedSceneInput();
    expectSameImage(renderer, input, "masked sphere over a masked plane");
    // The plane shows through where the sphere would be: its centre pixel is the plane's.
    const FrameImages deferred = render(renderer, input, RenderPath::Deferred);
    int covered = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            covered += testing::covered(deferred, x, y);
        }
    }
    EXPECT_GT(covered, int(kWidth * kHeight / 4));  // the plane
    const glm::vec4 plane = linearAt(deferred, kWidth / 2, kHeight / 2);
    EXPECT_EQ(plane.a, 1.0f);
}

// Not in the deferred CTest run: some of these frames fall back to the forward path on purpose.
class RenderPathChoice : public GpuTest {};

TEST_F(RenderPathChoice, WithMsaaScenesWithBlendedMaterialsRenderForward) {
    if (!hasDeferredMsaa(context())) {
        GTEST_SKIP() << "the device has no 4x MSAA for the HDR target or the visibility image";
    }
    // The material test (no blended draws) takes the deferred path with MSAA, markers and all.
    SceneOptions options;
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight}, HdrPrecision::Float32,
                              embeddedShaderCode(), 4);
    EXPECT_EQ(renderer.renderer().deferredUnavailableReason(), "");
    FrameInput input = session.frameInput(float(kWidth) / kHeight);
    input.path = RenderPath::Deferred;
    input.deferredShading = DeferredShading::Compute;
    input.lightMarkers = true;
    renderer.render(input);
    EXPECT_EQ(renderer.renderer().lastPath(), RenderPath::Deferred);

    // Blended materials are drawn forward over the shaded image, which with MSAA has no
    // samples left to blend with: an explicit request is an error, and frames fall back.
    Material glass;
    glass.name = "glass";
    glass.opacity = 0.4f;
    glass.alphaMode = AlphaMode::Blend;
    Scene scene = makeSphereAndPlane({}, glass, glass);
    HeadlessRenderer blended(context(), scene, {kWidth, kHeight}, HdrPrecision::Float32,
                             embeddedShaderCode(), 4);
    EXPECT_NE(blended.renderer().deferredUnavailableReason().find("MSAA"), std::string::npos);
    EXPECT_THROW(blended.renderer().requirePath(RenderPath::Deferred), UserError);
    const std::uint64_t before = Renderer::deferredFallbacks();
    blended.render(input);
    EXPECT_EQ(blended.renderer().lastPath(), RenderPath::Forward);
    EXPECT_EQ(Renderer::deferredFallbacks(), before + 1);
    // At one sample it can.
    blended.renderer().setSampleCount(1);
    EXPECT_EQ(blended.renderer().deferredUnavailableReason(), "");
    blended.render(input);
    EXPECT_EQ(blended.renderer().lastPath(), RenderPath::Deferred);
}

TEST_F(RenderPathChoice, AutoIsForwardAndAnExplicitChoiceIsKept) {
    SceneOptions options;
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight});
    EXPECT_EQ(renderer.renderer().resolvePath(RenderPath::Auto, 8), RenderPath::Forward);
    EXPECT_EQ(renderer.renderer().resolvePath(RenderPath::Forward, 8), RenderPath::Forward);
    EXPECT_EQ(renderer.renderer().resolvePath(RenderPath::Deferred, 8), RenderPath::Deferred);
}

TEST_F(RenderPathChoice, TexturedScenesNeedPerPixelTextureIndexing) {
    Material textured;
    textured.name = "textured";
    Scene scene = makeSphereAndPlane({}, textured, textured);
    scene.materials[0].baseColor.texture = addTexture(
        scene,
        makeImage(2, 2,
                  {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}},
                  "checker"),
        true, nearestSampler());
    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const std::string reason(renderer.renderer().deferredUnavailableReason());
    if (context().info().sampledImageArrayNonUniformIndexing) {
        EXPECT_EQ(reason, "");
    } else {
        EXPECT_NE(reason.find("textures"), std::string::npos) << reason;
        EXPECT_THROW(renderer.renderer().requirePath(RenderPath::Deferred), UserError);
    }
}

// The fragment-stage deferred shading (DeferredShading::Fragment): the G-buffer pass stores
// the rasteriser's own interpolated inputs and the fullscreen draw runs the forward path's
// shading on them, so where the compiler keeps the arithmetic as written (CPU devices) the
// image is the forward path's, bit for bit; elsewhere within kTolerance.
class FragmentStageShading : public GpuTest {
  protected:
    void expectForwardImage(HeadlessRenderer& renderer, FrameInput input, const std::string& what) {
        input.path = RenderPath::Forward;
        const FrameImages forward = renderer.render(input);
        input.path = RenderPath::Deferred;
        input.deferredShading = DeferredShading::Fragment;
        const FrameImages fragment = renderer.render(input);
        ASSERT_EQ(renderer.renderer().lastPath(), RenderPath::Deferred) << what;
        ASSERT_EQ(renderer.renderer().lastDeferredShading(), DeferredShading::Fragment) << what;
        const bool cpu = context().info().type == VK_PHYSICAL_DEVICE_TYPE_CPU;
        const Difference d = compare(forward, fragment, cpu ? 0.0 : kTolerance);
        EXPECT_EQ(d.coverageMismatches, 0) << what;
        EXPECT_EQ(d.outOfTolerance, 0) << what << ": worst relative " << d.worstRelative;
    }
};

TEST_F(FragmentStageShading, TheMaterialTestLooksAsOnTheForwardPath) {
    SceneOptions options;
    options.lightCount = 4;
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight});
    session.setTime(1.25);
    for (const ShadingModel model :
         {ShadingModel::BlinnPhong, ShadingModel::Pbr, ShadingModel::PbrCustom}) {
        for (const View view : {View::Final, View::Normal, View::GeometricNormal, View::Position,
                                View::Specular, View::Diffuse, View::BaseColor}) {
            FrameInput input = session.frameInput(float(kWidth) / kHeight);
            input.shading = {model, view, {}};
            expectForwardImage(
                renderer, input,
                std::string(rowOf(model).name) + " " + std::string(rowOf(view).name));
        }
    }
    FrameInput split = session.frameInput(float(kWidth) / kHeight);
    split.shading = {ShadingModel::BlinnPhong, View::Final, {}};
    split.splitRight = ShadingConfig{ShadingModel::PbrCustom,
                                     View::Final,
                                     {Ndf::Beckmann, Masking::SmithGgx, DiffuseTerm::Burley}};
    split.splitPosition = 0.37f;
    expectForwardImage(renderer, split, "split view");
    // The light markers are drawn forward over the shaded image.
    FrameInput markers = session.frameInput(float(kWidth) / kHeight);
    markers.lightMarkers = true;
    expectForwardImage(renderer, markers, "light markers");
}

TEST_F(FragmentStageShading, AnEnvironmentAndItsSkyboxLookAsOnTheForwardPath) {
    SceneOptions options;
    options.lightCount = 2;
    options.environment.kind = EnvironmentKind::Sky;
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight});
    renderer.renderer().setEnvironment(buildEnvironmentMap(session.environment()));
    FrameInput input = session.frameInput(float(kWidth) / kHeight);
    ASSERT_TRUE(input.environmentLit);
    input.skybox = true;
    for (const ShadingModel model : {ShadingModel::Pbr, ShadingModel::BlinnPhong}) {
        input.shading = {model, View::Final, {}};
        expectForwardImage(renderer, input, std::string(rowOf(model).name) + " under the sky");
    }
}

TEST_F(FragmentStageShading, BlendedMaterialsAndLightMarkersAreDrawnOverTheShadedImage) {
    const Scene scene = makeSphereBehindGlass();
    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const FrameInput input = glassSceneInput();
    expectForwardImage(renderer, input, "blended quad and light markers");
}

// The G-buffer pass runs the alpha test of the forward fragment shader: a cut sphere over a
// kept plane, as forward.
TEST_F(FragmentStageShading, AlphaMaskedMaterialsAreTestedInTheGbufferPass) {
    const Scene scene = makeCutSphereOverKeptPlane();
    HeadlessRenderer renderer(context(), scene, {kWidth, kHeight});
    const FrameInput input = maskedSceneInput();
    expectForwardImage(renderer, input, "masked sphere over a masked plane");
}

// What the G-buffer does not hold shades in the compute pass: the views of the texture
// coordinate and the tangent frame, and multisampled frames.
TEST_F(FragmentStageShading, WhatTheGbufferLacksShadesInTheComputePass) {
    SceneOptions options;
    options.lightCount = 1;
    Session session(options);
    HeadlessRenderer renderer(context(), session.scene(), {kWidth, kHeight});
    FrameInput input = session.frameInput(float(kWidth) / kHeight);
    input.path = RenderPath::Deferred;
    input.deferredShading = DeferredShading::Fragment;
    for (const View view : {View::Uv, View::Tangent, View::Bitangent}) {
        input.shading = {ShadingModel::Pbr, view, {}};
        renderer.render(input);
        EXPECT_EQ(renderer.renderer().lastDeferredShading(), DeferredShading::Compute)
            << rowOf(view).name;
    }
    input.shading = {ShadingModel::Pbr, View::Final, {}};
    input.splitRight = ShadingConfig{ShadingModel::Pbr, View::Uv, {}};
    renderer.render(input);
    EXPECT_EQ(renderer.renderer().lastDeferredShading(), DeferredShading::Compute);
    input.splitRight.reset();
    renderer.render(input);
    EXPECT_EQ(renderer.renderer().lastDeferredShading(), DeferredShading::Fragment);
    if (hasDeferredMsaa(context())) {
        renderer.renderer().setSampleCount(4);
        renderer.render(input);
        EXPECT_EQ(renderer.renderer().lastPath(), RenderPath::Deferred);
        EXPECT_EQ(renderer.renderer().lastDeferredShading(), DeferredShading::Compute);
    }
}

}  // namespace
}  // namespace shadelab::testing
