// Session keeps its own rules: the view exists for both halves' models and both halves show
// it; the light count stays within the rig.

#include <gtest/gtest.h>

#include "app/session.hpp"

namespace shadelab {
namespace {

SceneOptions materialTest() {
    SceneOptions options;  // no file: the built-in material-test scene
    options.useCache = false;
    return options;
}

TEST(Session, AModelWithoutTheViewFallsBackToFinal) {
    Session session(materialTest());
    session.setShading({ShadingModel::Pbr, View::D, {}});
    EXPECT_EQ(session.shading().view, View::D);
    session.setShading({ShadingModel::BlinnPhong, View::D, {}});
    EXPECT_EQ(session.shading().view, View::Final);
}

TEST(Session, BothHalvesShareAViewBothOffer) {
    Session session(materialTest());
    session.setShading({ShadingModel::Pbr, View::G, {}});
    session.setSplitRight(ShadingConfig{ShadingModel::PbrCustom, View::Normal, {}});
    ASSERT_TRUE(session.splitRight());
    EXPECT_EQ(session.splitRight()->view, View::G);  // the left half's view is shared
    // A right half without microfacet terms: G exists for neither half any more.
    session.setSplitRight(ShadingConfig{ShadingModel::BlinnPhong, View::G, {}});
    EXPECT_EQ(session.shading().view, View::Final);
    EXPECT_EQ(session.splitRight()->view, View::Final);
    EXPECT_FALSE(session.setView(View::F0));
    EXPECT_EQ(session.shading().view, View::Final);
    for (const View view : session.views()) {
        EXPECT_TRUE(viewOffered(view, ShadingModel::BlinnPhong)) << rowOf(view).name;
    }
    EXPECT_TRUE(session.setView(View::NDotL));
    EXPECT_EQ(session.splitRight()->view, View::NDotL);
    session.setSplitRight(std::nullopt);
    EXPECT_TRUE(session.setView(View::F0));
}

TEST(Session, ViewFitsIsTheRuleTheCommandLineChecks) {
    const ShadingConfig pbr{ShadingModel::Pbr, View::Final, {}};
    const ShadingConfig blinnPhong{ShadingModel::BlinnPhong, View::Final, {}};
    EXPECT_TRUE(Session::viewFits(View::D, pbr, std::nullopt));
    EXPECT_FALSE(Session::viewFits(View::D, pbr, blinnPhong));
    EXPECT_FALSE(Session::viewFits(View::D, blinnPhong, std::nullopt));
    EXPECT_TRUE(Session::viewFits(View::Position, blinnPhong, pbr));
}

TEST(Session, LightCountStaysWithinTheRig) {
    Session session(materialTest());
    session.setActiveLights(1u << 20);
    EXPECT_EQ(session.lights().size(), session.availableLights());
    EXPECT_LE(session.availableLights(), kMaxLights);
    session.setActiveLights(3);
    EXPECT_EQ(session.lights().size(), 3u);
    SceneOptions options = materialTest();
    options.lightCount = 1u << 20;
    EXPECT_EQ(Session(options).lights().size(), Session(options).availableLights());
}

}  // namespace
}  // namespace shadelab
