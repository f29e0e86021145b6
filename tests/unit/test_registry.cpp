// The shading registry: every row is complete, everything derived from it agrees with it
// (GLSL constants, README tables), and the reference's own statement of "pbr" matches the
// renderer's row for it.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "shading/brdf.hpp"
#include "shading/registry.hpp"

namespace shadelab {
namespace {

std::string readSourceFile(const std::string& relative) {
    std::ifstream in(std::string(SHADELAB_SOURCE_DIR) + "/" + relative, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Every row of one table: a unique CLI name, help text, a unique GLSL constant, a panel choice
// with the row's value, a key cycle position equal to its row, a reference function.
template <typename Row>
void expectCompleteRows(std::span<const Row> rows, const std::vector<NamedValue>& choices,
                        std::string_view prefix) {
    std::set<std::string_view> names;
    std::set<std::string> constants;
    ASSERT_EQ(choices.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& row = rows[i];
        EXPECT_EQ(std::size_t(row.id), i) << row.name;
        EXPECT_FALSE(row.name.empty());
        EXPECT_FALSE(row.help.empty()) << row.name;
        EXPECT_TRUE(names.insert(row.name).second) << "duplicate name " << row.name;
        EXPECT_TRUE(constants.insert(glslConstant(prefix, row.name)).second) << row.name;
        EXPECT_NE(row.reference, nullptr) << row.name;
        EXPECT_EQ(choices[i].name, row.name);
        EXPECT_EQ(choices[i].value, std::uint32_t(row.id));
        // The keys step through the rows in order and wrap around.
        EXPECT_EQ(cycled(rows, row.id, 1), rows[(i + 1) % rows.size()].id);
        EXPECT_EQ(cycled(rows, row.id, -1), rows[(i + rows.size() - 1) % rows.size()].id);
        EXPECT_EQ(findNamed(rows, row.name), row.id);
    }
}

TEST(Registry, EveryTermAndViewRowIsComplete) {
    expectCompleteRows(ndfs(), ndfChoices(), kNdfPrefix);
    expectCompleteRows(maskings(), maskingChoices(), kMaskingPrefix);
    expectCompleteRows(diffuses(), diffuseChoices(), kDiffusePrefix);
    expectCompleteRows(views(), viewChoices(), kViewPrefix);
    for (const NdfRow& row : ndfs()) {
        EXPECT_FALSE(row.glslCall.empty()) << row.name;
    }
    for (const MaskingRow& row : maskings()) {
        EXPECT_FALSE(row.glslCall.empty()) << row.name;
    }
    for (const DiffuseRow& row : diffuses()) {
        EXPECT_FALSE(row.glslCall.empty()) << row.name;
    }
}

TEST(Registry, EveryModelRowIsComplete) {
    const std::vector<NamedValue> choices = modelChoices();
    ASSERT_EQ(choices.size(), models().size());
    for (std::size_t i = 0; i < models().size(); ++i) {
        const ModelRow& row = models()[i];
        EXPECT_EQ(std::size_t(row.id), i);
        EXPECT_EQ(choices[i].name, row.name);
        EXPECT_FALSE(row.help.empty());
        EXPECT_TRUE(row.shader == "BlinnPhong" || row.shader == "PBR") << row.shader;
        // Every model offers "final" first, which switching models falls back to.
        EXPECT_EQ(viewsFor(row.id).front(), View::Final);
    }
    EXPECT_EQ(findNamed(models(), "pbr-custom"), ShadingModel::PbrCustom);
    EXPECT_EQ(findNamed(models(), "no-such-model"), std::nullopt);
}

TEST(Registry, ViewsOfEachModel) {
    EXPECT_TRUE(viewOffered(View::D, ShadingModel::Pbr));
    EXPECT_TRUE(viewOffered(View::F0, ShadingModel::PbrCustom));
    EXPECT_FALSE(viewOffered(View::G, ShadingModel::BlinnPhong));
    EXPECT_TRUE(viewOffered(View::Specular, ShadingModel::BlinnPhong));
    EXPECT_EQ(viewsFor(ShadingModel::BlinnPhong).size() + 4, viewsFor(ShadingModel::Pbr).size());
}

TEST(Registry, PbrCustomStartsWithGgxCookTorranceLambert) {
    const PbrTerms defaults;
    EXPECT_EQ(defaults.ndf, Ndf::Ggx);
    EXPECT_EQ(defaults.masking, Masking::CookTorrance);
    EXPECT_EQ(defaults.diffuse, DiffuseTerm::Lambert);
    EXPECT_EQ(effectiveTerms(ShadingModel::PbrCustom,
                             {Ndf::Gtr1, Masking::SmithGgx, DiffuseTerm::Burley}),
              (PbrTerms{Ndf::Gtr1, Masking::SmithGgx, DiffuseTerm::Burley}));
    EXPECT_TRUE(takesChosenTerms(ShadingModel::PbrCustom));
    EXPECT_FALSE(takesChosenTerms(ShadingModel::Pbr));
    EXPECT_FALSE(takesChosenTerms(ShadingModel::BlinnPhong));
}

// The renderer's row for "pbr" and the reference's own statement of it (brdf.cpp) are two
// independent writings of the README; either one changed alone fails here (and the GPU tests).
TEST(Registry, PbrRowAgreesWithTheReferenceStatement) {
    const PbrTerms readme{Ndf::BlinnPhong, Masking::CookTorrance, DiffuseTerm::Lambert};
    EXPECT_EQ(rowOf(ShadingModel::Pbr).fixedTerms, readme);
    EXPECT_EQ(reference::termsOfModel(ShadingModel::Pbr, PbrTerms{}), readme);
    EXPECT_EQ(effectiveTerms(ShadingModel::Pbr,
                             PbrTerms{Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Burley}),
              readme);
}

TEST(Registry, MaskingDerivedForAnotherNdfIsMarked) {
    EXPECT_TRUE(maskingMatches(Masking::CookTorrance, Ndf::Beckmann));
    EXPECT_TRUE(maskingMatches(Masking::SmithGgx, Ndf::Ggx));
    EXPECT_FALSE(maskingMatches(Masking::SmithGgx, Ndf::Beckmann));
    EXPECT_FALSE(maskingMatches(Masking::SchlickGgx, Ndf::BlinnPhong));
    EXPECT_EQ(maskingMismatchNote({Ndf::Beckmann, Masking::SmithGgx, DiffuseTerm::Lambert}),
              "smith-ggx is not the matching masking function for beckmann");
    EXPECT_EQ(maskingMismatchNote({Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Lambert}), "");
    for (const NamedValue& choice : maskingChoices()) {
        const bool derived = rowOf(Masking(choice.value)).derivedFor.has_value();
        EXPECT_EQ(choice.help.find("not the matching masking function") != std::string::npos,
                  derived)
            << choice.name;
    }
}

TEST(Registry, DescribesModelsAsTheTitleShowsThem) {
    EXPECT_EQ(describeModel(ShadingModel::Pbr, {}), "pbr");
    EXPECT_EQ(describeModel(ShadingModel::PbrCustom, {}),
              "pbr-custom (ggx, cook-torrance, lambert)");
    EXPECT_EQ(glslConstant(kViewPrefix, "n-dot-l"), "SL_VIEW_N_DOT_L");
}

// shaders/generated/ is written from the registry (target update-shading-glsl) and kept in the
// repository; it must be what the registry generates now.
TEST(Registry, GeneratedGlslIsCurrent) {
    EXPECT_EQ(readSourceFile("shaders/generated/shading_vocabulary.glsl"), vocabularyGlsl())
        << "run: cmake --build --preset release --target update-shading-glsl";
    EXPECT_EQ(readSourceFile("shaders/generated/pbr_terms.glsl"), pbrTermsGlsl())
        << "run: cmake --build --preset release --target update-shading-glsl";
}

// The README's tables of the vocabulary ("Shading vocabulary") list every row with its help.
template <typename Row>
std::string readmeTable(std::span<const Row> rows, const std::vector<NamedValue>& choices) {
    std::string table = "| Name | Meaning |\n|---|---|\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        table += "| `" + std::string(rows[i].name) + "` | " + choices[i].help + " |\n";
    }
    return table;
}

TEST(Registry, ReadmeTablesMatchTheRegistry) {
    const std::string readme = readSourceFile("README.md");
    const auto expectTable = [&](const char* heading, const std::string& table) {
        const std::string block = std::string("**") + heading + "**\n\n" + table;
        EXPECT_NE(readme.find(block), std::string::npos)
            << "README.md should contain, under \"Shading vocabulary\":\n"
            << block;
    };
    expectTable("Models (`--shading`, key M)", readmeTable(models(), modelChoices()));
    expectTable("NDFs (`--ndf`, key N)", readmeTable(ndfs(), ndfChoices()));
    expectTable("Masking terms (`--masking`, key G)", readmeTable(maskings(), maskingChoices()));
    expectTable("Diffuse terms (`--diffuse`, key B)", readmeTable(diffuses(), diffuseChoices()));
    expectTable("Views (`--view`, key V)", readmeTable(views(), viewChoices()));
}

}  // namespace
}  // namespace shadelab
