#include <gtest/gtest.h>

#include <set>

#include "scene/materialtest.hpp"
#include "scene/obj/obj_loader.hpp"

namespace shadelab {
namespace {

TEST(MaterialTest, HasDielectricsMetalsShininessLevelsAndAnEmitter) {
    const GeneratedModel model = generateMaterialTest();
    const Scene scene = loadObjFromText(model.obj, model.mtl, kMaterialTestName);
    std::set<float> shininess;
    std::set<float> specular;
    int metals = 0;
    int dielectrics = 0;
    int emitters = 0;
    for (const Material& m : scene.materials) {
        if (m.name.starts_with("metal")) {
            ++metals;
            EXPECT_EQ(m.metalness, 1.0f);
        } else if (m.name.starts_with("dielectric")) {
            ++dielectrics;
            EXPECT_EQ(m.metalness, 0.0f);
        }
        if (m.name.starts_with("metal") || m.name.starts_with("dielectric")) {
            shininess.insert(m.shininess);
            specular.insert(m.specular.r);
        }
        emitters += glm::length(m.emissive) > 0.0f;
    }
    EXPECT_EQ(metals, 21);
    EXPECT_EQ(dielectrics, 21);
    EXPECT_EQ(emitters, 1);
    EXPECT_EQ(shininess.size(), 7u);
    EXPECT_EQ(*shininess.begin(), 1.0f);
    EXPECT_EQ(*shininess.rbegin(), 4096.0f);
    EXPECT_EQ(specular.size(), 3u);
    // Around the origin and below the spec's light at y = 9.3.
    EXPECT_LT(glm::length(scene.bounds.center() - glm::vec3(0, 0.8f, 0)), 0.5f);
    EXPECT_LT(scene.bounds.max.y, 9.3f);
    EXPECT_GE(scene.bounds.min.y, 0.0f);
}

TEST(MaterialTest, GenerationIsDeterministic) {
    const GeneratedModel a = generateMaterialTest();
    const GeneratedModel b = generateMaterialTest();
    EXPECT_EQ(a.obj, b.obj);
    EXPECT_EQ(a.mtl, b.mtl);
    EXPECT_NE(a.mtl.find("Pr 4096"), std::string::npos);
    EXPECT_NE(a.mtl.find("Pm 1"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
