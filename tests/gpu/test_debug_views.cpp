// The vector debug views (the README's vectors n, v, l, h) checked against analytic values per
// pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "shared/gpu_types.h"
#include "test_scenes.hpp"

namespace shadelab::testing {
namespace {

constexpr std::uint32_t kWidth = 160;
constexpr std::uint32_t kHeight = 120;
constexpr float kAspect = float(kWidth) / float(kHeight);

class DebugViews : public GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        Material sphere;
        sphere.name = "sphere";
        Material plane;
        plane.name = "plane";
        scene_ = makeSphereAndPlane(shape_, sphere, plane);
        renderer_ =
            std::make_unique<HeadlessRenderer>(context(), scene_, VkExtent2D{kWidth, kHeight});
    }
    void TearDown() override {
        renderer_.reset();
        GpuTest::TearDown();
    }

    FrameImages renderView(View view) {
        return renderer_->render(
            makeInput(camera_, kAspect, lights_, {ShadingModel::BlinnPhong, view, {}}));
    }

    // Which surface a world position lies on; tessellation puts sphere points up to
    // r (1 - cos(pi / segments)) inside the sphere.
    enum class Surface { Sphere, Plane, None };
    Surface classify(const glm::vec3& p) const {
        const float sag = shape_.radius * (1.0f - std::cos(3.14159265f / float(shape_.rings)));
        const float d = glm::length(p - shape_.center);
        if (d <= shape_.radius + 1e-4f && d >= shape_.radius - sag - 1e-4f) {
            return Surface::Sphere;
        }
        if (std::abs(p.y) < 1e-5f && std::abs(p.x) <= shape_.planeHalfSize + 1e-4f &&
            std::abs(p.z) <= shape_.planeHalfSize + 1e-4f) {
            return Surface::Plane;
        }
        return Surface::None;
    }

    // The largest distance, over the covered pixels, between the vector a view shows and the
    // one `expected` computes from the pixel's world position.
    template <typename Expected>
    static float worstVectorError(const FrameImages& positions, const FrameImages& shown,
                                  Expected expected) {
        float worst = 0.0f;
        for (std::uint32_t y = 0; y < kHeight; ++y) {
            for (std::uint32_t x = 0; x < kWidth; ++x) {
                if (covered(positions, x, y)) {
                    const glm::vec3 p = glm::vec3(linearAt(positions, x, y));
                    worst = std::max(worst,
                                     glm::length(glm::vec3(linearAt(shown, x, y)) - expected(p)));
                }
            }
        }
        return worst;
    }

    SphereAndPlane shape_;
    Scene scene_;
    FlyCamera camera_ = makeCamera({0.3f, 2.4f, 4.6f}, {0.0f, 0.8f, 0.0f});
    std::vector<PointLight> lights_ = {{{3.0f, 5.0f, 2.0f}, {1.0f, 1.0f, 1.0f}}};
    std::unique_ptr<HeadlessRenderer> renderer_;
};

TEST_F(DebugViews, PositionsLieOnTheSurfacesAndReprojectOntoTheirPixels) {
    const FrameImages positions = renderView(View::Position);
    const glm::mat4 viewProjection = camera_.projection(kAspect) * camera_.view();
    int sphere = 0;
    int plane = 0;
    double worstPixelError = 0.0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            if (!covered(positions, x, y)) {
                continue;
            }
            const glm::vec3 p = glm::vec3(linearAt(positions, x, y));
            const Surface surface = classify(p);
            ASSERT_NE(surface, Surface::None)
                << "pixel " << x << "," << y << " at " << p.x << "," << p.y << "," << p.z;
            (surface == Surface::Sphere ? sphere : plane)++;
            const glm::vec4 clip = viewProjection * glm::vec4(p, 1.0f);
            const double px = (clip.x / clip.w + 1.0) * 0.5 * kWidth;
            const double py = (1.0 - clip.y / clip.w) * 0.5 * kHeight;  // top row first
            worstPixelError =
                std::max({worstPixelError, std::abs(px - (x + 0.5)), std::abs(py - (y + 0.5))});
        }
    }
    // Both surfaces are in view, and each position is the point seen through its pixel
    // centre: attribute interpolation in float is far better than 1/100 pixel.
    EXPECT_GT(sphere, 2000);
    EXPECT_GT(plane, 2000);
    EXPECT_LT(worstPixelError, 0.01);
}

TEST_F(DebugViews, NormalsMatchTheAnalyticNormals) {
    const FrameImages positions = renderView(View::Position);
    const FrameImages normals = renderView(View::Normal);
    const float worst = worstVectorError(positions, normals, [&](const glm::vec3& p) {
        return classify(p) == Surface::Sphere ? glm::normalize(p - shape_.center)
                                              : glm::vec3(0.0f, 1.0f, 0.0f);
    });
    // Exact vertex normals make the interpolated normal parallel to p - c (see
    // test_scenes.hpp): what remains is float rounding, about 1e-6; 1e-4 leaves margin
    // while catching any real error (a wrong space or missing normalisation is > 1e-2).
    EXPECT_LT(worst, 1e-4f);
}

TEST_F(DebugViews, ViewDirectionPointsFromThePositionToTheCamera) {
    const FrameImages positions = renderView(View::Position);
    const FrameImages views = renderView(View::ViewDir);
    const float worst = worstVectorError(
        positions, views, [&](const glm::vec3& p) { return glm::normalize(camera_.position - p); });
    EXPECT_LT(worst, 1e-5f);  // the same float arithmetic as the shader, up to rounding
}

TEST_F(DebugViews, LightDirectionPointsFromThePositionToLightZero) {
    lights_.push_back({{-4.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}});  // must not matter
    const FrameImages positions = renderView(View::Position);
    const FrameImages directions = renderView(View::LightDir);
    const float worst = worstVectorError(positions, directions, [&](const glm::vec3& p) {
        return glm::normalize(lights_[0].position - p);
    });
    EXPECT_LT(worst, 1e-5f);
}

TEST_F(DebugViews, HalfVectorBisectsLightAndViewDirections) {
    const FrameImages positions = renderView(View::Position);
    const FrameImages halves = renderView(View::HalfDir);
    const float worst = worstVectorError(positions, halves, [&](const glm::vec3& p) {
        return glm::normalize(glm::normalize(lights_[0].position - p) +
                              glm::normalize(camera_.position - p));
    });
    EXPECT_LT(worst, 1e-5f);
}

// The display image (what a window shows, and what PNG files hold) is the sRGB encoding of
// the linear image clamped to [0, 1].
TEST_F(DebugViews, DisplayImageIsTheSrgbEncodingOfTheClampedLinearImage) {
    // The normal view has negative and positive components, so clamping is exercised.
    for (const View view : {View::Final, View::Normal}) {
        const FrameImages images = renderView(view);
        int worst = 0;
        for (std::size_t i = 0; i < std::size_t(kWidth) * kHeight; ++i) {
            for (int c = 0; c < 3; ++c) {
                const double linear = std::clamp(double(images.linear[i * 4 + c]), 0.0, 1.0);
                const double encoded = linear <= 0.0031308
                                           ? 12.92 * linear
                                           : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
                const int expected = int(std::lround(encoded * 255.0));
                worst = std::max(worst, std::abs(int(images.display[i * 4 + c]) - expected));
            }
        }
        EXPECT_LE(worst, 1) << "view " << rowOf(view).name;  // 1/255: the encoder's rounding
    }
}

}  // namespace
}  // namespace shadelab::testing
