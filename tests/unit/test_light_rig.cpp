#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/frame_clock.hpp"
#include "app/light_rig.hpp"
#include "app/session.hpp"
#include "scene/materialtest.hpp"
#include "scene/obj/obj_loader.hpp"

namespace shadelab {
namespace {

bool strictlyOutside(const Bounds& bounds, const glm::vec3& p) {
    return glm::any(glm::lessThan(p, bounds.min)) || glm::any(glm::greaterThan(p, bounds.max));
}

float extentOf(const Bounds& bounds) {
    const glm::vec3 size = bounds.size();
    return std::max({size.x, size.y, size.z});
}

Bounds materialTestBounds() {
    const GeneratedModel model = generateMaterialTest();
    return loadObjFromText(model.obj, model.mtl, "materialtest").bounds;
}

void expectWellPlaced(const Bounds& bounds, const char* what) {
    const LightRig rig(bounds);
    ASSERT_EQ(rig.size(), LightRig::kMaxLights) << what;
    const auto& lights = rig.startLights();
    // Outside at every time of the orbit, not only at the start: 48 steps of a full turn.
    const double turn = 2.0 * std::numbers::pi / LightRig::kAngularSpeed;
    for (int step = 0; step < 48; ++step) {
        const auto moved = rig.lightsAt(turn * step / 48.0, LightRig::kMaxLights);
        for (std::size_t i = 0; i < moved.size(); ++i) {
            ASSERT_TRUE(strictlyOutside(bounds, moved[i].position))
                << what << ": light " << i << " at step " << step << " of 48";
        }
    }
    // The lights the number keys choose (1-9) keep a clear distance from each other.
    const float extent = extentOf(bounds);
    for (std::size_t i = 0; i < 9; ++i) {
        for (std::size_t j = i + 1; j < 9; ++j) {
            EXPECT_GT(glm::distance(lights[i].position, lights[j].position), 0.15f * extent)
                << what << ": lights " << i << " and " << j;
        }
    }
    // Every light of the dome has its own position.
    for (std::size_t i = 1; i < lights.size(); ++i) {
        EXPECT_GT(glm::distance(lights[i].position, lights[i - 1].position), 1e-3f * extent)
            << what << ": light " << i;
    }
}

TEST(LightRig, LightZeroIsTheSpecLightForTheMaterialTest) {
    const LightRig rig(materialTestBounds());
    EXPECT_EQ(rig.startLights()[0].position, glm::vec3(0.0f, 9.3f, -3.0f));
    EXPECT_EQ(rig.startLights()[0].color, glm::vec3(1.0f, 1.0f, 0.8f));
}

TEST(LightRig, LightsAreOutsideTheModelAndApartForModelsOfAnySize) {
    expectWellPlaced(materialTestBounds(), "material test");
    expectWellPlaced({{-5e-4f, -5e-4f, -5e-4f}, {5e-4f, 5e-4f, 5e-4f}}, "1 mm box");
    expectWellPlaced({{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}}, "unit box");
    expectWellPlaced({{-5000, -5000, -5000}, {5000, 5000, 5000}}, "10 km box");
    expectWellPlaced({{-10, 0, -10}, {10, 0.01f, 10}}, "flat slab");
    expectWellPlaced({{-0.05f, -25, -0.05f}, {0.05f, 25, 0.05f}}, "tall pole");
    expectWellPlaced({{100, 200, 300}, {101, 201, 301}}, "box far from the origin");
    // A model containing the spec light's position moves light 0 out of it.
    expectWellPlaced({{-20, -20, -20}, {20, 20, 20}}, "box around [0, 9.3, -3]");
    // A thin wall the spec light starts beside but would orbit through.
    expectWellPlaced({{-5, 0, -0.1f}, {5, 10, 0.1f}}, "thin wall");
}

TEST(LightRig, RingLightsHaveClearlyDifferentColours) {
    const LightRig rig(materialTestBounds());
    const auto& lights = rig.startLights();
    for (std::size_t i = 0; i < 9; ++i) {
        for (std::size_t j = i + 1; j < 9; ++j) {
            const glm::vec3 a = lights[i].color /
                                std::max({lights[i].color.r, lights[i].color.g, lights[i].color.b});
            const glm::vec3 b = lights[j].color /
                                std::max({lights[j].color.r, lights[j].color.g, lights[j].color.b});
            EXPECT_GT(glm::distance(a, b), 0.3f) << "lights " << i << " and " << j;
        }
    }
}

TEST(LightRig, LightsOrbitTheVerticalAxisKeepingHeightAndRadius) {
    const Bounds bounds = materialTestBounds();
    const LightRig rig(bounds);
    const double halfTurn = std::numbers::pi / LightRig::kAngularSpeed;
    const auto start = rig.lightsAt(0.0, 9);
    const auto half = rig.lightsAt(halfTurn, 9);
    const auto quarter = rig.lightsAt(halfTurn / 2, 9);
    for (std::size_t i = 0; i < 9; ++i) {
        const glm::vec3 p = start[i].position - rig.axis();
        EXPECT_NEAR(half[i].position.y, start[i].position.y, 1e-6f);
        EXPECT_NEAR(half[i].position.x - rig.axis().x, -p.x, 1e-4f);  // opposite side
        EXPECT_NEAR(half[i].position.z - rig.axis().z, -p.z, 1e-4f);
        const glm::vec3 q = quarter[i].position - rig.axis();
        EXPECT_NEAR(std::hypot(q.x, q.z), std::hypot(p.x, p.z), 1e-4f);
        // Counter-clockwise seen from above: +x turns towards -z.
        EXPECT_NEAR(q.x, p.z, 1e-4f);
        EXPECT_NEAR(q.z, -p.x, 1e-4f);
    }
}

TEST(LightRig, ExplicitLightsReplaceTheGeneratedOnes) {
    const LightRig rig(Bounds{{-1, -1, -1}, {1, 1, 1}},
                       {{{5, 5, 5}, {1, 0, 0}}, {{-5, 5, 5}, {0, 0, 1}}});
    ASSERT_EQ(rig.size(), 2u);
    EXPECT_EQ(rig.lightsAt(0, 10).size(), 2u);
    EXPECT_EQ(rig.lightsAt(0, 10)[1].color, glm::vec3(0, 0, 1));
}

TEST(SessionAnimation, PositionsDependOnTotalTimeNotOnTheSteps) {
    SceneOptions options;
    options.lightCount = 9;
    Session oneStep(options);
    Session manySteps(options);
    Session unevenSteps(options);
    oneStep.advance(2.5);
    for (int i = 0; i < 250; ++i) {
        manySteps.advance(0.01);
    }
    // The viewer's own steps (frameStep), a 1 s frame among them: the camera's step is capped
    // there, the animation's must not be.
    for (const double step : {0.05, 1.0, 0.25, 0.7, 0.5}) {
        unevenSteps.advance(frameStep(step).animationSeconds);
    }
    for (std::size_t i = 0; i < 9; ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(oneStep.lights()[i].position[c], manySteps.lights()[i].position[c], 1e-5f);
            EXPECT_NEAR(oneStep.lights()[i].position[c], unevenSteps.lights()[i].position[c],
                        1e-5f);
        }
    }
    EXPECT_NE(oneStep.lights()[0].position, Session(options).lights()[0].position);  // it moved
}

// At 1 frame per second the lights still move in real time; only the camera's step is capped.
TEST(SessionAnimation, SlowFramesKeepRealTimeOnlyTheCameraIsCapped) {
    SceneOptions options;
    options.lightCount = 3;
    Session realTime(options);
    Session oneFramePerSecond(options);
    realTime.advance(6.0);
    for (int frame = 0; frame < 6; ++frame) {
        oneFramePerSecond.advance(frameStep(1.0).animationSeconds);
    }
    EXPECT_DOUBLE_EQ(oneFramePerSecond.time(), 6.0);
    for (std::size_t i = 0; i < 3; ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(oneFramePerSecond.lights()[i].position[c], realTime.lights()[i].position[c],
                        1e-5f);
        }
    }
    EXPECT_FLOAT_EQ(frameStep(1.0).cameraSeconds, kMaxCameraStepSeconds);
    EXPECT_FLOAT_EQ(frameStep(0.01).cameraSeconds, 0.01f);
    EXPECT_DOUBLE_EQ(frameStep(-1.0).animationSeconds, 0.0);  // a clock that went back
}

TEST(SessionAnimation, AStoppedAnimationHoldsTheLights) {
    SceneOptions options;
    Session session(options);
    session.advance(1.0);
    const glm::vec3 before = session.lights()[0].position;
    session.setAnimating(false);
    session.advance(3.0);
    EXPECT_EQ(session.lights()[0].position, before);
    session.setAnimating(true);
    session.advance(1.0);
    EXPECT_NE(session.lights()[0].position, before);
}

TEST(SessionAnimation, ActiveLightCountIsClampedToTheRig) {
    SceneOptions options;
    Session session(options);
    EXPECT_EQ(session.lights().size(), 1u);
    session.setActiveLights(0);
    EXPECT_TRUE(session.lights().empty());
    session.setActiveLights(5000);
    EXPECT_EQ(session.lights().size(), LightRig::kMaxLights);
}

}  // namespace
}  // namespace shadelab
