// Textured materials against the CPU reference: with NEAREST sampling from level 0, every
// covered pixel of the uv, base-color and normal views and of the final image matches the
// reference fed with the texel it looks up itself from the pixel's uv (src/shading/textures).
// Also normal mapping with mirrored UVs, alpha MASK and BLEND, and double- vs single-sided
// materials.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <sstream>

#include "gpu_fixture.hpp"
#include "reference_compare.hpp"
#include "render/headless.hpp"
#include "shading/conversions.hpp"
#include "shading/models.hpp"
#include "shading/registry.hpp"
#include "shading/textures.hpp"
#include "shared/gpu_types.h"
#include "test_scenes.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 96;
constexpr std::uint32_t kHeight = 96;
constexpr float kAspect = 1.0f;
// As the untextured model tests: float shading against the double reference.
constexpr Tolerance kTolerance{2e-5, 2e-3};
// Pixels whose texture coordinate lies this close (in texels) to a texel edge are skipped:
// there the GPU's fixed-point sub-texel position may round to the neighbouring texel.
constexpr double kTexelEdgeMargin = 0.01;

// The world point seen through the centre of pixel (x, y) on the plane z = planeZ.
glm::dvec3 pointOnPlane(const glm::mat4& viewProjection, std::uint32_t x, std::uint32_t y,
                        double planeZ) {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(viewProjection));
    const double ndcX = 2.0 * (x + 0.5) / kWidth - 1.0;
    const double ndcY = 1.0 - 2.0 * (y + 0.5) / kHeight;  // top row first, +y up
    glm::dvec4 nearPoint = inverse * glm::dvec4(ndcX, ndcY, 0.0, 1.0);
    glm::dvec4 farPoint = inverse * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    const glm::dvec3 a = glm::dvec3(nearPoint) / nearPoint.w;
    const glm::dvec3 b = glm::dvec3(farPoint) / farPoint.w;
    const double t = (planeZ - a.z) / (b.z - a.z);
    return a + t * (b - a);
}

bool nearTexelEdge(const glm::dvec2& uv, const TextureImage& image) {
    const auto near = [](double texels) {
        const double f = texels - std::floor(texels);
        return f < kTexelEdgeMargin || f > 1.0 - kTexelEdgeMargin;
    };
    return near(uv.x * image.width) || near(uv.y * image.height);
}

// Near a texel edge in any of the material's maps (each has its own coordinate transform).
bool nearAnyTexelEdge(const Scene& scene, const Material& material, const glm::dvec2& uv) {
    for (const TextureSlot* slot :
         {&material.baseColor, &material.specularMap, &material.emissiveMap, &material.roughnessMap,
          &material.metalnessMap, &material.normalMap, &material.occlusionMap,
          &material.opacityMap}) {
        if (slot->present()) {
            const Texture& texture = scene.textures[std::size_t(slot->texture)];
            if (nearTexelEdge(reference::slotCoordinate(*slot, uv), scene.images[texture.image])) {
                return true;
            }
        }
    }
    return false;
}

glm::dvec3 rgb(const FrameImages& images, std::uint32_t x, std::uint32_t y) {
    return glm::dvec3(glm::vec3(linearAt(images, x, y)));
}

std::string vectorText(const glm::dvec3& v) {
    std::ostringstream text;
    text << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return text.str();
}

class TexturedShading : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        // The deferred path samples textures with a per-pixel index; devices without that
        // (lavapipe) render textured scenes forward, which RenderPathChoice tests.
        if (testRenderPath() == RenderPath::Deferred &&
            !context().info().sampledImageArrayNonUniformIndexing) {
            GTEST_SKIP() << "the deferred path needs shaderSampledImageArrayNonUniformIndexing";
        }
    }

    void TearDown() override {
        renderer_.reset();
        GpuTest::TearDown();
    }

    void build(const Scene& scene) {
        scene_ = scene;
        renderer_ =
            std::make_unique<HeadlessRenderer>(context(), scene_, VkExtent2D{kWidth, kHeight});
    }

    FrameInput input(ShadingModel model, View view) const {
        return makeInput(camera_, kAspect, lights_, {model, view, {}}, ambient_);
    }

    FrameImages render(ShadingModel model, View view) {
        return renderer_->render(input(model, view));
    }

    // Every covered pixel away from texel edges of material 0's maps: `check(x, y, uv)` with
    // the uv view's value. Returns how many pixels were checked.
    int forEachTexturedPixel(
        ShadingModel model,
        const std::function<void(std::uint32_t, std::uint32_t, const glm::dvec2&)>& check) {
        const FrameImages uvs = render(model, View::Uv);
        int checked = 0;
        for (std::uint32_t y = 0; y < kHeight; ++y) {
            for (std::uint32_t x = 0; x < kWidth; ++x) {
                if (!covered(uvs, x, y)) {
                    continue;
                }
                const glm::dvec2 uv = glm::dvec2(rgb(uvs, x, y));
                if (nearAnyTexelEdge(scene_, scene_.materials[0], uv)) {
                    continue;
                }
                check(x, y, uv);
                ++checked;
            }
        }
        return checked;
    }

    Scene scene_;
    FlyCamera camera_ = makeCamera({0.0f, 0.0f, 3.2f}, {0.0f, 0.0f, 0.0f});
    std::vector<PointLight> lights_ = {{{1.5f, 2.0f, 3.0f}, {1.0f, 0.9f, 0.8f}},
                                       {{-2.0f, -1.0f, 2.0f}, {0.3f, 0.4f, 0.5f}}};
    glm::vec3 ambient_{0.05f, 0.06f, 0.07f};
    std::unique_ptr<HeadlessRenderer> renderer_;
};

// A quad whose base colour is a 2x2 texture (repeated twice by the slot's scale, and
// offset), with a data texture holding roughness (g) and metalness (b), an emissive map and
// an occlusion map (rotated and scaled), each with another wrap mode. `srgbColours`: the base
// colour and emissive maps are sRGB-encoded, as colour maps are; else linear.
Scene texturedQuadScene(bool srgbColours = true) {
    Scene scene;
    scene.name = "textured quad";
    const std::int32_t base = addTexture(
        scene,
        makeImage(
            2, 2,
            {{230, 40, 40, 255}, {40, 200, 60, 255}, {50, 60, 220, 255}, {250, 250, 250, 255}},
            "base colour"),
        srgbColours, nearestSampler(TextureWrap::Repeat));
    const std::int32_t data = addTexture(
        scene,
        makeImage(2, 2, {{0, 60, 0, 255}, {0, 200, 255, 255}, {0, 130, 90, 255}, {0, 255, 30, 255}},
                  "roughness and metalness"),
        false, nearestSampler(TextureWrap::MirroredRepeat));
    const std::int32_t emissive = addTexture(
        scene,
        makeImage(2, 2, {{0, 0, 0, 255}, {60, 20, 0, 255}, {0, 0, 0, 255}, {0, 30, 50, 255}},
                  "emissive"),
        srgbColours, nearestSampler(TextureWrap::ClampToEdge));
    const std::int32_t occlusion = addTexture(
        scene,
        makeImage(2, 2, {{255, 0, 0, 255}, {100, 0, 0, 255}, {30, 0, 0, 255}, {200, 0, 0, 255}},
                  "occlusion"),
        false, nearestSampler(TextureWrap::Repeat));

    Material material;
    material.name = "textured";
    material.diffuse = {0.9f, 0.8f, 0.7f};
    material.specular = {0.5f, 0.4f, 0.3f};
    material.emissive = {1.0f, 1.0f, 1.0f};
    material.shininess = 40.0f;
    material.metalness = 0.8f;
    material.baseColor.texture = base;
    material.baseColor.scale = {2.0f, 2.0f};
    material.baseColor.offset = {0.25f, 0.0f};
    material.roughnessMap = {data, 1};
    material.metalnessMap = {data, 2};
    material.roughnessFactor = 0.9f;
    material.emissiveMap.texture = emissive;
    material.occlusionMap.texture = occlusion;
    material.occlusionMap.rotation = 0.5f;  // KHR_texture_transform's rotation
    material.occlusionMap.scale = {1.5f, 0.75f};
    material.occlusionStrength = 0.7f;
    scene.materials = {material};
    addQuad(scene, {});
    return scene;
}

TEST_F(TexturedShading, UvViewIsTheInterpolatedTextureCoordinate) {
    build(texturedQuadScene());
    const FrameImages uvs = render(ShadingModel::BlinnPhong, View::Uv);
    const glm::mat4 viewProjection = camera_.projection(kAspect) * camera_.view();
    double worst = 0.0;
    int pixels = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            if (!covered(uvs, x, y)) {
                continue;
            }
            const glm::dvec3 p = pointOnPlane(viewProjection, x, y, 0.0);
            const glm::dvec2 expected((p.x + 1.0) / 2.0, (1.0 - p.y) / 2.0);
            worst = std::max(worst, glm::length(glm::dvec2(rgb(uvs, x, y)) - expected));
            ++pixels;
        }
    }
    EXPECT_GT(pixels, 3000);
    EXPECT_LT(worst, 1e-4);  // float interpolation of the pixel centre, far below a texel
}

// Linear (UNORM) texels arrive exactly; sRGB-encoded ones through the device's decoder,
// whose precision Vulkan leaves to the implementation: lavapipe's is off by up to about 1%
// for dark values, hence its own bound.
// More textures than the 16 samplers per stage every device allows: 40 quads, each with a
// material of its own whose base colour is a 1x1 texture of its own colour. On devices
// without dynamic indexing each material's textures come from its own descriptor set; on
// the others from the scene's array. Either way every quad shows exactly its texel.
TEST_F(TexturedShading, EveryOneOfManyTexturesIsSampledByItsOwnMaterial) {
    constexpr int kColumns = 8;
    constexpr int kRows = 5;
    Scene scene;
    scene.name = "many textures";
    std::vector<glm::dvec3> expected;
    for (int i = 0; i < kColumns * kRows; ++i) {
        const glm::u8vec4 texel(std::uint8_t(20 + 5 * i), std::uint8_t(240 - 4 * i),
                                std::uint8_t(i % 2 == 0 ? 60 + 3 * i : 200 - 2 * i), 255);
        expected.push_back(glm::dvec3(texel) / 255.0);
        Material material;
        material.name = "texture " + std::to_string(i);
        material.diffuse = {1.0f, 1.0f, 1.0f};
        material.baseColor.texture =
            addTexture(scene, makeImage(1, 1, {texel}, material.name), false, nearestSampler());
        scene.materials.push_back(material);
        const float x = -1.2f + 0.3f * float(i % kColumns);
        const float y = -0.75f + 0.3f * float(i / kColumns);
        Quad quad;
        quad.min = {x + 0.02f, y + 0.02f};
        quad.max = {x + 0.28f, y + 0.28f};
        quad.material = std::uint32_t(i);
        addQuad(scene, quad);
    }
    build(scene);
    const FrameImages shown = render(ShadingModel::BlinnPhong, View::BaseColor);
    std::vector<int> pixelsOf(expected.size(), 0);
    int unexpected = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            if (!covered(shown, x, y)) {
                continue;
            }
            const glm::dvec3 got = rgb(shown, x, y);
            const auto match = std::find_if(expected.begin(), expected.end(), [&](auto& colour) {
                return glm::length(got - colour) < 1e-5;
            });
            if (match == expected.end()) {
                ++unexpected;
            } else {
                ++pixelsOf[std::size_t(match - expected.begin())];
            }
        }
    }
    EXPECT_EQ(unexpected, 0);
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_GT(pixelsOf[i], 20) << "texture " << i;
    }
}

TEST_F(TexturedShading, BaseColorViewIsFactorTimesTheTexelTheReferenceLooksUp) {
    for (const bool srgb : {false, true}) {
        SCOPED_TRACE(srgb ? "sRGB texture" : "linear texture");
        build(texturedQuadScene(srgb));
        const Material& material = scene_.materials[0];
        const FrameImages shown = render(ShadingModel::BlinnPhong, View::BaseColor);
        double worstRelative = 0.0;
        std::set<std::uint32_t> texelsSeen;
        const int checked = forEachTexturedPixel(
            ShadingModel::BlinnPhong, [&](std::uint32_t x, std::uint32_t y, const glm::dvec2& uv) {
                const reference::TexturedInputs inputs = reference::applyTextures(
                    material, reference::lookUpTexels(scene_, material, uv));
                const glm::dvec3 got = rgb(shown, x, y);
                for (int c = 0; c < 3; ++c) {
                    worstRelative =
                        std::max(worstRelative, std::abs(got[c] - inputs.params.diffuse[c]) /
                                                    inputs.params.diffuse[c]);
                }
                const glm::dvec2 st = reference::slotCoordinate(material.baseColor, uv);
                texelsSeen.insert(reference::wrappedTexelIndex(st.y, 2, TextureWrap::Repeat) * 2 +
                                  reference::wrappedTexelIndex(st.x, 2, TextureWrap::Repeat));
            });
        EXPECT_GT(checked, 2500);
        EXPECT_EQ(texelsSeen.size(), 4u);  // every texel of the 2x2 image is on screen
        EXPECT_LT(worstRelative, srgb ? 2e-2 : 1e-6);
        std::printf("base-color view, %s texture: worst relative error %.3g\n",
                    srgb ? "sRGB" : "linear", worstRelative);
    }
}

// Linear colour maps, so that the comparison is as tight as for untextured materials (the
// sRGB decoder's precision is the base-color view test's subject).
TEST_F(TexturedShading, FinalImageMatchesTheReferenceFedWithItsOwnTexels) {
    build(texturedQuadScene(false));
    const Material& material = scene_.materials[0];
    for (const auto model : {ShadingModel::BlinnPhong, ShadingModel::Pbr}) {
        const FrameImages positions = render(model, View::Position);
        const FrameImages normals = render(model, View::Normal);
        const FrameImages shaded = render(model, View::Final);
        const FrameInput frame = input(model, View::Final);
        reference::SceneLighting lighting;
        lighting.camera = glm::dvec3(frame.cameraPosition);
        lighting.ambient = glm::dvec3(frame.ambient);
        for (const PointLight& light : lights_) {
            lighting.lights.push_back({glm::dvec3(light.position), glm::dvec3(light.color)});
        }
        int failures = 0;
        std::string first;
        const int checked = forEachTexturedPixel(model, [&](std::uint32_t x, std::uint32_t y,
                                                            const glm::dvec2& uv) {
            const reference::TexturedInputs inputs =
                reference::applyTextures(material, reference::lookUpTexels(scene_, material, uv));
            reference::ShadingPoint point{rgb(positions, x, y), rgb(normals, x, y)};
            const glm::dvec3 want =
                reference::shade(model, inputs.params, effectiveTerms(model, {}), point, lighting);
            const glm::dvec3 got = rgb(shaded, x, y);
            for (int c = 0; c < 3; ++c) {
                const double error = std::abs(got[c] - want[c]);
                if (!(error <= kTolerance.absolute + kTolerance.relative * std::abs(want[c]))) {
                    if (failures++ == 0) {
                        first = "pixel " + std::to_string(x) + "," + std::to_string(y) + ": gpu " +
                                vectorText(got) + " reference " + vectorText(want);
                    }
                }
            }
        });
        EXPECT_GT(checked, 2500);
        EXPECT_EQ(failures, 0) << rowOf(model).name << ": " << first;
    }
}

// A quad whose left half has u running left to right and whose right half is mirrored (u
// right to left), both with one constant tilted normal-map texel. Mirroring flips the
// tangent, so the shading normal mirrors in x; the bitangent (+y, decreasing v) stays.
Scene mirroredNormalMapScene(bool vertexTangents) {
    Scene scene;
    scene.name = "mirrored normal map";
    const std::int32_t normal = addTexture(
        scene, makeImage(1, 1, {{200, 90, 230, 255}}, "tilted normal"), false, nearestSampler());
    Material material;
    material.name = "normal mapped";
    material.normalMap.texture = normal;
    material.normalScale = 0.8f;
    scene.materials = {material};
    Quad left;
    left.min = {-1.0f, -1.0f};
    left.max = {0.0f, 1.0f};
    left.uvTopLeft = {0.0f, 0.0f};
    left.uvBottomRight = {1.0f, 1.0f};
    Quad right = left;
    right.min = {0.0f, -1.0f};
    right.max = {1.0f, 1.0f};
    right.uvTopLeft = {1.0f, 0.0f};
    right.uvBottomRight = {0.0f, 1.0f};
    if (vertexTangents) {
        left.tangent = {1.0f, 0.0f, 0.0f, 1.0f};
        right.tangent = {-1.0f, 0.0f, 0.0f, -1.0f};
    }
    addQuad(scene, left);
    addQuad(scene, right);
    return scene;
}

TEST_F(TexturedShading, MirroredUvsShadeTheNormalMapMirrored) {
    for (const bool vertexTangents : {false, true}) {
        SCOPED_TRACE(vertexTangents ? "vertex tangents" : "derivative frame");
        build(mirroredNormalMapScene(vertexTangents));
        const glm::dvec3 texel = glm::dvec3(200.0, 90.0, 230.0) / 255.0;
        const glm::dvec3 n(0.0, 0.0, 1.0);
        const glm::dvec3 b(0.0, 1.0, 0.0);
        const glm::dvec3 leftNormal =
            reference::perturbedNormal(n, glm::dvec3(1.0, 0.0, 0.0), b, texel, 0.8);
        const glm::dvec3 rightNormal =
            reference::perturbedNormal(n, glm::dvec3(-1.0, 0.0, 0.0), b, texel, 0.8);
        ASSERT_GT(std::abs(leftNormal.x), 0.2);  // the tilt is visible

        const FrameImages positions = render(ShadingModel::BlinnPhong, View::Position);
        const FrameImages normals = render(ShadingModel::BlinnPhong, View::Normal);
        const FrameImages tangents = render(ShadingModel::BlinnPhong, View::Tangent);
        const FrameImages bitangents = render(ShadingModel::BlinnPhong, View::Bitangent);
        const FrameImages geometric = render(ShadingModel::BlinnPhong, View::GeometricNormal);
        double worst = 0.0;
        int leftPixels = 0;
        int rightPixels = 0;
        for (std::uint32_t y = 0; y < kHeight; ++y) {
            for (std::uint32_t x = 0; x < kWidth; ++x) {
                if (!covered(positions, x, y)) {
                    continue;
                }
                const bool left = rgb(positions, x, y).x < 0.0;
                (left ? leftPixels : rightPixels)++;
                const glm::dvec3 t(left ? 1.0 : -1.0, 0.0, 0.0);
                worst = std::max(
                    {worst, glm::length(rgb(normals, x, y) - (left ? leftNormal : rightNormal)),
                     glm::length(rgb(tangents, x, y) - t), glm::length(rgb(bitangents, x, y) - b),
                     glm::length(rgb(geometric, x, y) - n)});
            }
        }
        EXPECT_GT(leftPixels, 1000);
        EXPECT_GT(rightPixels, 1000);
        EXPECT_LT(worst, 1e-4);
    }
}

// The quad's opacity comes from its base-colour texture's alpha: 0 and 1 on the diagonal.
TEST_F(TexturedShading, AlphaMaskDiscardsTexelsBelowTheCutoff) {
    Scene scene;
    scene.name = "masked quad";
    const std::int32_t base = addTexture(
        scene,
        makeImage(
            2, 2,
            {{255, 255, 255, 40}, {255, 255, 255, 200}, {255, 255, 255, 140}, {255, 255, 255, 100}},
            "masked"),
        true, nearestSampler());
    Material material;
    material.baseColor.texture = base;
    material.alphaMode = AlphaMode::Mask;
    material.alphaCutoff = 0.5f;
    scene.materials = {material};
    addQuad(scene, {});
    build(scene);

    const FrameImages positions = render(ShadingModel::BlinnPhong, View::Position);
    const glm::mat4 viewProjection = camera_.projection(kAspect) * camera_.view();
    int kept = 0;
    int discarded = 0;
    int wrong = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            const glm::dvec3 p = pointOnPlane(viewProjection, x, y, 0.0);
            if (std::abs(p.x) > 0.98 || std::abs(p.y) > 0.98) {
                continue;  // off the quad or at its edge
            }
            const glm::dvec2 uv((p.x + 1.0) / 2.0, (1.0 - p.y) / 2.0);
            if (nearTexelEdge(uv, scene.images[0]) || std::abs(p.x) < 0.02 ||
                std::abs(p.y) < 0.02) {
                continue;
            }
            const double alpha =
                reference::nearestTexel(scene.images[0], true, nearestSampler(), uv).a;
            const bool expectKept = alpha >= 0.5;
            (expectKept ? kept : discarded)++;
            wrong += covered(positions, x, y) != expectKept;
        }
    }
    EXPECT_GT(kept, 1000);
    EXPECT_GT(discarded, 1000);
    EXPECT_EQ(wrong, 0);
}

// A half-transparent quad in front of an opaque one: the final image is the blend of the two
// surfaces' reference radiances, a L_front + (1 - a) L_back, whichever order the draws have.
TEST_F(TexturedShading, AlphaBlendMixesTheReferenceColoursOfBothSurfaces) {
    for (const bool blendedFirst : {true, false}) {
        SCOPED_TRACE(blendedFirst ? "blended draw first" : "blended draw last");
        Scene scene;
        scene.name = "glass over wall";
        Material wall;
        wall.name = "wall";
        wall.diffuse = {0.2f, 0.7f, 0.3f};
        Material glass;
        glass.name = "glass";
        glass.diffuse = {0.9f, 0.3f, 0.2f};
        glass.opacity = 0.4f;
        glass.alphaMode = AlphaMode::Blend;
        scene.materials = {wall, glass};
        Quad back;
        back.min = {-2.0f, -2.0f};
        back.max = {2.0f, 2.0f};
        back.z = -0.5f;
        back.material = 0;
        Quad front;
        front.min = {-0.6f, -0.6f};
        front.max = {0.6f, 0.6f};
        front.z = 0.5f;
        front.material = 1;
        if (blendedFirst) {
            addQuad(scene, front);
            addQuad(scene, back);
        } else {
            addQuad(scene, back);
            addQuad(scene, front);
        }
        build(scene);

        const FrameImages shaded = render(ShadingModel::BlinnPhong, View::Final);
        const FrameInput frame = input(ShadingModel::BlinnPhong, View::Final);
        const glm::mat4 viewProjection = frame.viewProjection;
        reference::SceneLighting lighting;
        lighting.camera = glm::dvec3(frame.cameraPosition);
        lighting.ambient = glm::dvec3(frame.ambient);
        for (const PointLight& light : lights_) {
            lighting.lights.push_back({glm::dvec3(light.position), glm::dvec3(light.color)});
        }
        const auto radiance = [&](const Material& material, const glm::dvec3& p) {
            return reference::shade(ShadingModel::BlinnPhong, reference::toReference(material),
                                    PbrTerms{}, {p, glm::dvec3(0.0, 0.0, 1.0)}, lighting);
        };
        int blended = 0;
        double worst = 0.0;
        for (std::uint32_t y = 0; y < kHeight; ++y) {
            for (std::uint32_t x = 0; x < kWidth; ++x) {
                const glm::dvec3 onFront = pointOnPlane(viewProjection, x, y, 0.5);
                if (std::abs(onFront.x) > 0.58 || std::abs(onFront.y) > 0.58) {
                    continue;
                }
                const glm::dvec3 onBack = pointOnPlane(viewProjection, x, y, -0.5);
                const double a = glass.opacity;
                const glm::dvec3 want =
                    a * radiance(glass, onFront) + (1.0 - a) * radiance(wall, onBack);
                const glm::dvec3 got = rgb(shaded, x, y);
                // The reference points come from the pixel-centre ray, not from the GPU's
                // interpolated positions: a looser bound than the per-pixel model tests.
                worst = std::max(worst, glm::length(got - want) / glm::length(want));
                ++blended;
                EXPECT_TRUE(covered(shaded, x, y));
            }
        }
        EXPECT_GT(blended, 1000);
        EXPECT_LT(worst, 1e-3);
    }
}

Scene singleQuad(bool doubleSided) {
    Scene scene;
    scene.name = doubleSided ? "double-sided quad" : "single-sided quad";
    Material material;
    material.doubleSided = doubleSided;
    scene.materials = {material};
    addQuad(scene, {});
    return scene;
}

TEST_F(TexturedShading, SingleSidedBackFacesAreCulledDoubleSidedOnesFaceTheViewer) {
    for (const bool doubleSided : {false, true}) {
        SCOPED_TRACE(doubleSided ? "double-sided" : "single-sided");
        build(singleQuad(doubleSided));
        for (const float side : {1.0f, -1.0f}) {
            camera_ = makeCamera({0.0f, 0.0f, 3.2f * side}, {0.0f, 0.0f, 0.0f});
            const FrameImages normals = render(ShadingModel::BlinnPhong, View::Normal);
            const FrameImages geometric = render(ShadingModel::BlinnPhong, View::GeometricNormal);
            int pixels = 0;
            double worst = 0.0;
            for (std::uint32_t y = 0; y < kHeight; ++y) {
                for (std::uint32_t x = 0; x < kWidth; ++x) {
                    if (covered(normals, x, y)) {
                        ++pixels;
                        const glm::dvec3 towardsViewer(0.0, 0.0, side);
                        worst = std::max({worst, glm::length(rgb(normals, x, y) - towardsViewer),
                                          glm::length(rgb(geometric, x, y) - towardsViewer)});
                    }
                }
            }
            if (side < 0.0f && !doubleSided) {
                EXPECT_EQ(pixels, 0) << "the back face of a single-sided quad is culled";
            } else {
                EXPECT_GT(pixels, 3000) << "side " << side;
                EXPECT_LT(worst, 1e-6) << "side " << side;
            }
        }
    }
}

// The same textured plane as 2 triangles and as a grid of 2048 triangles about two pixels
// wide, so that nearly every 2x2 pixel quad straddles triangle edges. Mip mapping follows the
// screen-space derivatives of the texture coordinate, computed across each quad; they include
// the quad's pixels outside the triangle (helper invocations), which must see the material
// as the covered ones do. The coordinate is affine over the plane, so both images sample the
// same levels: a texture of noise at a level of detail of about 1.5 tells levels apart.
TEST_F(TexturedShading, TinyTrianglesSampleTheMipLevelsLargeOnesDo) {
    std::vector<glm::u8vec4> noise;
    std::uint32_t state = 12345u;
    for (int i = 0; i < 64 * 64; ++i) {
        state = state * 1664525u + 1013904223u;
        const auto value = std::uint8_t(state >> 24);
        noise.push_back({value, std::uint8_t(255 - value), std::uint8_t(value / 2 + 64), 255});
    }
    const auto scene = [&](int cells) {
        Scene result;
        result.name = std::to_string(cells) + "x" + std::to_string(cells) + " textured quads";
        Material material;
        material.baseColor.texture =
            addTexture(result, makeImage(64, 64, noise, "noise"), false, SamplerSettings{});
        result.materials = {material};
        constexpr float kUvRepeat = 2.5f;
        for (int row = 0; row < cells; ++row) {
            for (int column = 0; column < cells; ++column) {
                Quad quad;
                const float step = 2.0f / float(cells);
                quad.min = {-1.0f + step * float(column), 1.0f - step * float(row + 1)};
                quad.max = {quad.min.x + step, quad.min.y + step};
                quad.uvTopLeft = kUvRepeat * glm::vec2(column, row) / float(cells);
                quad.uvBottomRight = kUvRepeat * glm::vec2(column + 1, row + 1) / float(cells);
                addQuad(result, quad);
            }
        }
        return result;
    };
    build(scene(1));
    const FrameImages large = render(ShadingModel::BlinnPhong, View::BaseColor);
    build(scene(32));
    const FrameImages tiny = render(ShadingModel::BlinnPhong, View::BaseColor);
    int pixels = 0;
    double worst = 0.0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            if (covered(large, x, y) && covered(tiny, x, y)) {
                ++pixels;
                worst = std::max(worst, glm::length(rgb(large, x, y) - rgb(tiny, x, y)));
            }
        }
    }
    std::printf("tiny against large triangles: worst base-colour difference %.3g\n", worst);
    EXPECT_GT(pixels, 3000);
    // Rounding of the interpolated coordinate may move a level of detail by a hair; a wrong
    // derivative moves it by whole levels, which changes noise by tenths.
    EXPECT_LT(worst, 1e-2);
}

}  // namespace
}  // namespace shadelab::testing
