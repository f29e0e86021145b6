// The full shading models: robustness over a dense direction grid, reciprocity, the split of
// L_o into the debug views, and closed-form cases.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference_test_support.hpp"
#include "shading/brdf.hpp"
#include "shading/models.hpp"
#include "shading/terms.hpp"

namespace shadelab::reference {
namespace {

using test_support::allPbrTerms;
using test_support::describe;
using test_support::Frame;
using test_support::isFinite;
using test_support::maxAbsDifference;
using test_support::tiltedNormal;

constexpr double kPi = std::numbers::pi;

constexpr std::array kAllTerms{Term::Ambient, Term::Emissive, Term::Diffuse, Term::Specular,
                               Term::NDotL,   Term::NDotH,    Term::NDotV,   Term::HDotV,
                               Term::D,       Term::F,        Term::G,       Term::F0};

// A point at `origin` with normal n, the camera along v and one light along l.
struct LitPoint {
    ShadingPoint point;
    SceneLighting lighting;
};

const glm::dvec3 kOrigin(1.0, -2.0, 0.5);

LitPoint litPoint(const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l,
                  const glm::dvec3& lightColor = glm::dvec3(1.0),
                  const glm::dvec3& ambient = glm::dvec3(0.1, 0.2, 0.3)) {
    return {{kOrigin, n}, {kOrigin + 3.0 * v, ambient, {{kOrigin + 2.0 * l, lightColor}}}};
}

MaterialParams sampleMaterial() {
    MaterialParams m;
    m.diffuse = {0.5, 0.25, 0.125};
    m.specular = {0.2, 0.4, 0.6};
    m.emissive = {0.01, 0.02, 0.03};
    m.shininess = 16.0;
    m.metalness = 0.25;
    return m;
}

// (model, terms) pairs: Blinn-Phong once, PBR with every combination.
struct Variant {
    ShadingModel model;
    PbrTerms terms;
    std::string name;
};

std::vector<Variant> allVariants() {
    std::vector<Variant> variants{{ShadingModel::BlinnPhong, {}, "BlinnPhong"}};
    for (const PbrTerms& terms : allPbrTerms()) {
        variants.push_back({ShadingModel::PbrCustom, terms, "PbrCustom " + describe(terms)});
    }
    return variants;
}

bool hasTerm(ShadingModel model, Term which) {
    return model != ShadingModel::BlinnPhong ||
           !(which == Term::D || which == Term::F || which == Term::G || which == Term::F0);
}

TEST(ReferenceModels, SpecAndCustomTermDefaults) {
    const PbrTerms spec = termsOfModel(ShadingModel::Pbr, PbrTerms{});
    EXPECT_EQ(spec.ndf, Ndf::BlinnPhong);
    EXPECT_EQ(spec.masking, Masking::CookTorrance);
    EXPECT_EQ(spec.diffuse, DiffuseTerm::Lambert);
    const PbrTerms custom;
    EXPECT_EQ(custom.ndf, Ndf::Ggx);
    EXPECT_EQ(custom.masking, Masking::CookTorrance);
    EXPECT_EQ(custom.diffuse, DiffuseTerm::Lambert);
}

TEST(ReferenceModels, NoNanOrInfOnDenseGrid) {
    const Frame frame(tiltedNormal());
    const glm::dvec3 n = frame.n;
    const std::vector<double> cosines{-1.0, -0.5, -1e-9, 0.0, 1e-12, 1e-6,     1e-3,
                                      0.05, 0.3,  0.5,   0.7, 0.9,   0.999999, 1.0};
    const std::vector<double> azimuths{0.0, 0.5 * kPi, kPi - 1e-9, kPi, 1.5 * kPi};
    std::vector<std::pair<glm::dvec3, glm::dvec3>> pairs;  // (v, l)
    for (double cv : cosines) {
        const glm::dvec3 v = frame.direction(cv, 0.0);
        for (double cl : cosines) {
            for (double phi : azimuths) {
                pairs.emplace_back(v, frame.direction(cl, phi));
            }
        }
        // v.h -> 0: l exactly opposite v, and l a hair away from it.
        pairs.emplace_back(v, -v);
        pairs.emplace_back(v, glm::normalize(-v + 1e-9 * frame.t));
        pairs.emplace_back(v, glm::normalize(-v + 1e-9 * frame.b));
        pairs.emplace_back(v, v);
    }

    for (const Variant& variant : allVariants()) {
        for (double shininess : {0.0, 1.0, 32.0, 1e6}) {
            for (double metalness : {0.0, 0.5, 1.0}) {
                MaterialParams m = sampleMaterial();
                m.shininess = shininess;
                m.metalness = metalness;
                for (const auto& pair : pairs) {
                    const glm::dvec3& v = pair.first;
                    const glm::dvec3& l = pair.second;
                    const auto where = [&] {
                        return variant.name + " shininess " + std::to_string(shininess) +
                               " metalness " + std::to_string(metalness) + " n.v " +
                               std::to_string(glm::dot(n, v)) + " n.l " +
                               std::to_string(glm::dot(n, l));
                    };
                    ASSERT_TRUE(isFinite(brdf(variant.model, m, variant.terms, n, v, l)))
                        << where();
                    const LitPoint s = litPoint(n, v, l);
                    ASSERT_TRUE(
                        isFinite(shade(variant.model, m, variant.terms, s.point, s.lighting)))
                        << where();
                    for (Term which : kAllTerms) {
                        if (hasTerm(variant.model, which)) {
                            ASSERT_TRUE(isFinite(
                                term(variant.model, which, m, variant.terms, s.point, s.lighting)))
                                << where() << " term " << static_cast<int>(which);
                        }
                    }
                }
            }
        }
    }
}

TEST(ReferenceModels, NoNanOrInfForDegeneratePositions) {
    // Camera or light exactly at the shaded point: the direction falls back to n.
    const glm::dvec3 n = tiltedNormal();
    const MaterialParams m = sampleMaterial();
    for (const Variant& variant : allVariants()) {
        for (const SceneLighting& lighting :
             {SceneLighting{kOrigin, glm::dvec3(0.1), {{kOrigin + n, glm::dvec3(1.0)}}},
              SceneLighting{kOrigin + n, glm::dvec3(0.1), {{kOrigin, glm::dvec3(1.0)}}},
              SceneLighting{kOrigin, glm::dvec3(0.1), {{kOrigin, glm::dvec3(1.0)}}}}) {
            const ShadingPoint point{kOrigin, n};
            EXPECT_TRUE(isFinite(shade(variant.model, m, variant.terms, point, lighting)))
                << variant.name;
        }
    }
}

TEST(ReferenceModels, BrdfsAreReciprocal) {
    const Frame frame(tiltedNormal());
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const Variant& variant : allVariants()) {
        for (int sample = 0; sample < 400; ++sample) {
            MaterialParams m;
            m.diffuse = {unit(rng), unit(rng), unit(rng)};
            m.specular = {unit(rng), unit(rng), unit(rng)};
            m.metalness = unit(rng);
            m.shininess = sample % 10 == 0 ? 0.0 : std::pow(10.0, 4.0 * unit(rng));
            // Mostly above the surface, some below.
            const glm::dvec3 v = frame.direction(1.2 * unit(rng) - 0.2, 2.0 * kPi * unit(rng));
            const glm::dvec3 l = frame.direction(1.2 * unit(rng) - 0.2, 2.0 * kPi * unit(rng));
            const glm::dvec3 forward = brdf(variant.model, m, variant.terms, frame.n, v, l);
            const glm::dvec3 backward = brdf(variant.model, m, variant.terms, frame.n, l, v);
            for (int c = 0; c < 3; ++c) {
                // Relative, with an absolute floor far below any shading value: values near
                // zero differ in their last bits with the compiler's contraction choices.
                ASSERT_LE(std::abs(forward[c] - backward[c]),
                          1e-12 * std::max(std::abs(forward[c]), std::abs(backward[c])) + 1e-14)
                    << variant.name << " sample " << sample << " channel " << c;
            }
        }
    }
}

TEST(ReferenceModels, SpecularIsZeroWhereItsFormulaIsZeroOverZero) {
    // Axis-aligned so that n.v and n.l are exactly 0 where intended. The lobe has a finite,
    // non-zero limit as n.v -> 0+ (G falls like n.v); the README sets it to 0 at 0 itself.
    const glm::dvec3 n(0.0, 0.0, 1.0);
    const glm::dvec3 grazing(1.0, 0.0, 0.0);
    const glm::dvec3 below = glm::normalize(glm::dvec3(1.0, 0.0, -0.2));
    const glm::dvec3 above = glm::normalize(glm::dvec3(-0.5, 0.3, 0.8));
    const MaterialParams m = sampleMaterial();
    for (const PbrTerms& terms : allPbrTerms()) {
        for (const glm::dvec3& away : {grazing, below}) {
            EXPECT_EQ(pbrSpecularBrdf(m, terms, n, away, above), glm::dvec3(0.0))
                << describe(terms);
            EXPECT_EQ(pbrSpecularBrdf(m, terms, n, above, away), glm::dvec3(0.0))
                << describe(terms);
        }
        EXPECT_GT(pbrSpecularBrdf(m, terms, n, glm::normalize(glm::dvec3(1e-9, 0.0, 1.0)),
                                  glm::normalize(glm::dvec3(1.0, 0.0, 1e-9)))
                      .x,
                  0.0)
            << describe(terms);
    }
}

TEST(ReferenceModels, OneLightShadeIsTheSumOfItsViewTerms) {
    const Frame frame(tiltedNormal());
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const Variant& variant : allVariants()) {
        for (int sample = 0; sample < 100; ++sample) {
            MaterialParams m = sampleMaterial();
            m.shininess = std::pow(10.0, 3.0 * unit(rng));
            m.metalness = unit(rng);
            const LitPoint s =
                litPoint(frame.n, frame.direction(1.1 * unit(rng) - 0.1, 0.0),
                         frame.direction(1.1 * unit(rng) - 0.1, 2.0 * kPi * unit(rng)),
                         {unit(rng), unit(rng), unit(rng)});
            const auto view = [&](Term which) {
                return term(variant.model, which, m, variant.terms, s.point, s.lighting);
            };
            const glm::dvec3 sum = view(Term::Emissive) + view(Term::Ambient) +
                                   view(Term::Diffuse) + view(Term::Specular);
            // Bit for bit: the GPU's debug views are compared with these values.
            EXPECT_EQ(shade(variant.model, m, variant.terms, s.point, s.lighting), sum)
                << variant.name << " sample " << sample;
        }
    }
}

TEST(ReferenceModels, ShadeSumsLightsAndAddsAmbientAndEmissionOnce) {
    const Frame frame(tiltedNormal());
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const MaterialParams m = sampleMaterial();
    for (const Variant& variant : allVariants()) {
        SceneLighting all{kOrigin + 4.0 * frame.direction(0.7, 0.3), {0.05, 0.1, 0.15}, {}};
        for (int i = 0; i < 6; ++i) {
            all.lights.push_back(
                {kOrigin + (1.0 + 3.0 * unit(rng)) *
                               frame.direction(1.2 * unit(rng) - 0.2, 2.0 * kPi * unit(rng)),
                 {unit(rng), unit(rng), unit(rng)}});
        }
        const ShadingPoint point{kOrigin, frame.n};
        glm::dvec3 expected = m.emissive + all.ambient * m.diffuse;
        for (const PointLight& light : all.lights) {
            const SceneLighting one{all.camera, all.ambient, {light}};
            expected += term(variant.model, Term::Diffuse, m, variant.terms, point, one) +
                        term(variant.model, Term::Specular, m, variant.terms, point, one);
        }
        const glm::dvec3 actual = shade(variant.model, m, variant.terms, point, all);
        EXPECT_LT(maxAbsDifference(actual, expected), 1e-14 * test_support::maxComponent(expected))
            << variant.name;
        // And without lights only ambient and emission remain.
        const SceneLighting dark{all.camera, all.ambient, {}};
        EXPECT_EQ(shade(variant.model, m, variant.terms, point, dark),
                  m.emissive + all.ambient * m.diffuse)
            << variant.name;
    }
}

// n = v = l: n.h = n.l = n.v = h.v = 1, so F = F0, G = 1 and each NDF is at its peak D(1)
// ((alpha_p + 2) / (2 pi) for Blinn-Phong, Beckmann and GGX; ReferenceNdf tests the peaks).
TEST(ReferenceModels, HandComputedAtNormalIncidence) {
    const glm::dvec3 n(0.0, 1.0, 0.0);
    const LitPoint s = litPoint(n, n, n);
    const MaterialParams m = sampleMaterial();  // alpha_p = 16, M = 0.25
    const glm::dvec3 base = m.emissive + s.lighting.ambient * m.diffuse;

    // Blinn-Phong: Kd / pi + (16 + 2) / 8 Ks.
    const glm::dvec3 blinnPhong = base + m.diffuse / kPi + 2.25 * m.specular;
    EXPECT_LT(
        maxAbsDifference(shade(ShadingModel::BlinnPhong, m, {}, s.point, s.lighting), blinnPhong),
        1e-14);

    // PBR: F0 = 0.75 0.04 + 0.25 c_mat; specular D F0 / 4 = 18 / (8 pi) F0.
    const glm::dvec3 f0 = 0.75 * glm::dvec3(0.04) + 0.25 * m.diffuse;
    const glm::dvec3 lambert = m.diffuse / kPi * (1.0 - f0) * 0.75;
    const glm::dvec3 burley = m.diffuse / kPi * 0.75;  // both retro-reflection factors are 1
    EXPECT_NEAR(ndf(Ndf::Ggx, 1.0, m.shininess), 18.0 / (2.0 * kPi), 1e-13);
    for (const PbrTerms& terms : allPbrTerms()) {
        const glm::dvec3 specular = ndf(terms.ndf, 1.0, m.shininess) / 4.0 * f0;
        const glm::dvec3 expected =
            base + specular + (terms.diffuse == DiffuseTerm::Lambert ? lambert : burley);
        EXPECT_LT(maxAbsDifference(shade(ShadingModel::PbrCustom, m, terms, s.point, s.lighting),
                                   expected),
                  1e-14)
            << describe(terms);
    }
}

// "pbr" is the README's model, whatever terms are passed and whatever the renderer's registry
// says: the Blinn-Phong NDF, Cook-Torrance masking, Schlick's Fresnel on h.v and Lambert
// (1 - F)(1 - M), each written out here from the README's equations. The configuration has
// G < 1 (v and l close together at grazing angles) and a broad lobe, so that every term matters.
TEST(ReferenceModels, PbrIsTheReadmeModelWhateverTermsArePassed) {
    const glm::dvec3 n(0.0, 1.0, 0.0);
    const glm::dvec3 v = glm::normalize(glm::dvec3(0.9, 0.25, 0.1));
    const glm::dvec3 l = glm::normalize(glm::dvec3(0.85, 0.3, -0.15));
    const glm::dvec3 h = glm::normalize(v + l);
    const LitPoint s = litPoint(n, v, l);
    MaterialParams m = sampleMaterial();  // M = 0.25
    m.shininess = 2.0;
    const double nDotH = glm::dot(n, h), nDotV = glm::dot(n, v), nDotL = glm::dot(n, l);
    const double hDotV = glm::dot(h, v);

    const double d = (m.shininess + 2.0) / (2.0 * kPi) * std::pow(nDotH, m.shininess);
    const double g = std::min({1.0, 2.0 * nDotH * nDotV / hDotV, 2.0 * nDotH * nDotL / hDotV});
    ASSERT_LT(g, 0.5);
    const glm::dvec3 f0 = (1.0 - m.metalness) * glm::dvec3(0.04) + m.metalness * m.diffuse;
    const glm::dvec3 f = f0 + (1.0 - f0) * std::pow(1.0 - hDotV, 5.0);
    const glm::dvec3 diffuse = m.diffuse / kPi * (1.0 - f) * (1.0 - m.metalness);
    const glm::dvec3 specular = d * g * f / (4.0 * nDotV * nDotL);
    const glm::dvec3 expected = m.emissive + s.lighting.ambient * m.diffuse +
                                (diffuse + specular) * nDotL * s.lighting.lights[0].color;
    for (const PbrTerms& passed : allPbrTerms()) {
        EXPECT_LT(
            maxAbsDifference(shade(ShadingModel::Pbr, m, passed, s.point, s.lighting), expected),
            1e-14 * test_support::maxComponent(expected))
            << describe(passed);
    }
    // pbr-custom with the same terms is the same model; with GGX it is not.
    EXPECT_LT(maxAbsDifference(shade(ShadingModel::PbrCustom, m,
                                     {Ndf::BlinnPhong, Masking::CookTorrance, DiffuseTerm::Lambert},
                                     s.point, s.lighting),
                               expected),
              1e-14 * test_support::maxComponent(expected));
    EXPECT_GT(maxAbsDifference(shade(ShadingModel::PbrCustom, m, PbrTerms{}, s.point, s.lighting),
                               expected),
              1e-3 * test_support::maxComponent(expected));
}

// v = n and l at 60 degrees from it in the xy-plane: n.l = 1/2, h at 30 degrees, so
// n.h = h.v = sqrt(3) / 2. A light colour other than 1 checks the per-channel product.
TEST(ReferenceModels, HandComputedOffAxis) {
    const glm::dvec3 n(0.0, 1.0, 0.0);
    const glm::dvec3 l(std::sqrt(3.0) / 2.0, 0.5, 0.0);
    const glm::dvec3 lightColor(2.0, 1.0, 0.5);
    const LitPoint s = litPoint(n, n, l, lightColor);
    const MaterialParams m = sampleMaterial();
    const double c = std::sqrt(3.0) / 2.0;
    const glm::dvec3 base = m.emissive + s.lighting.ambient * m.diffuse;

    const glm::dvec3 blinnPhong =
        base + (m.diffuse / kPi + 2.25 * std::pow(c, 16.0) * m.specular) * 0.5 * lightColor;
    EXPECT_LT(
        maxAbsDifference(shade(ShadingModel::BlinnPhong, m, {}, s.point, s.lighting), blinnPhong),
        1e-14);

    // The README's pbr: D = 18 / (2 pi) c^16; G = min(1, 2 c 1 / c, 2 c (1/2) / c) = 1;
    // specular = D F G / (4 1 (1/2)) = D F / 2, times n.l = 1/2.
    const glm::dvec3 f0 = 0.75 * glm::dvec3(0.04) + 0.25 * m.diffuse;
    const glm::dvec3 f = f0 + (1.0 - f0) * std::pow(1.0 - c, 5.0);
    const double d = 18.0 / (2.0 * kPi) * std::pow(c, 16.0);
    const glm::dvec3 specular = d * f / 2.0;
    const glm::dvec3 diffuse = m.diffuse / kPi * (1.0 - f) * 0.75;
    const glm::dvec3 pbr = base + (diffuse + specular) * 0.5 * lightColor;
    EXPECT_LT(maxAbsDifference(shade(ShadingModel::Pbr, m, PbrTerms{}, s.point, s.lighting), pbr),
              1e-14);

    // The views of the same configuration.
    const auto view = [&](Term which) {
        return term(ShadingModel::Pbr, which, m, PbrTerms{}, s.point, s.lighting);
    };
    EXPECT_NEAR(view(Term::NDotL).x, 0.5, 1e-14);
    EXPECT_NEAR(view(Term::NDotH).y, c, 1e-14);
    EXPECT_NEAR(view(Term::NDotV).z, 1.0, 1e-14);
    EXPECT_NEAR(view(Term::HDotV).x, c, 1e-14);
    EXPECT_NEAR(view(Term::D).x, d, 1e-13);
    EXPECT_LT(maxAbsDifference(view(Term::G), glm::dvec3(1.0)), 1e-15);
    EXPECT_LT(maxAbsDifference(view(Term::F), f), 1e-14);
    EXPECT_EQ(view(Term::F0), f0);
    EXPECT_LT(maxAbsDifference(view(Term::Diffuse), diffuse * 0.5 * lightColor), 1e-14);
    EXPECT_LT(maxAbsDifference(view(Term::Specular), specular * 0.5 * lightColor), 1e-14);
    EXPECT_EQ(view(Term::Ambient), s.lighting.ambient * m.diffuse);
    EXPECT_EQ(view(Term::Emissive), m.emissive);
}

TEST(ReferenceModels, ViewsOfBackFacingDirectionsAreClamped) {
    const Frame frame(tiltedNormal());
    const LitPoint s = litPoint(frame.n, frame.direction(-0.3, 0.0), frame.direction(-0.6, 1.0));
    const MaterialParams m = sampleMaterial();
    // Both below the surface, so h is too: n.h < 0.
    for (Term which : {Term::NDotL, Term::NDotV, Term::NDotH, Term::Diffuse, Term::Specular}) {
        EXPECT_EQ(term(ShadingModel::Pbr, which, m, {}, s.point, s.lighting), glm::dvec3(0.0))
            << static_cast<int>(which);
    }
    // h.v is the one raw dot product: h bisects v and l, so it is cos of half their angle.
    EXPECT_GT(term(ShadingModel::Pbr, Term::HDotV, m, {}, s.point, s.lighting).x, 0.0);
}

TEST(ReferenceModels, BlinnPhongHasNoMicrofacetTerms) {
    const glm::dvec3 n(0.0, 1.0, 0.0);
    const LitPoint s = litPoint(n, n, n);
    for (Term which : {Term::D, Term::F, Term::G, Term::F0}) {
        EXPECT_THROW(term(ShadingModel::BlinnPhong, which, {}, {}, s.point, s.lighting),
                     std::invalid_argument);
        EXPECT_NO_THROW(term(ShadingModel::Pbr, which, {}, {}, s.point, s.lighting));
    }
}

TEST(ReferenceModels, LightTermsAreZeroWithoutLights) {
    const glm::dvec3 n(0.0, 1.0, 0.0);
    const ShadingPoint point{kOrigin, n};
    const SceneLighting dark{kOrigin + n, glm::dvec3(0.5), {}};
    const MaterialParams m = sampleMaterial();
    for (Term which : {Term::Diffuse, Term::Specular, Term::NDotL, Term::NDotH, Term::HDotV,
                       Term::D, Term::F, Term::G}) {
        EXPECT_EQ(term(ShadingModel::Pbr, which, m, {}, point, dark), glm::dvec3(0.0))
            << static_cast<int>(which);
    }
    EXPECT_EQ(term(ShadingModel::Pbr, Term::NDotV, m, {}, point, dark), glm::dvec3(1.0));
    EXPECT_EQ(term(ShadingModel::Pbr, Term::Ambient, m, {}, point, dark), 0.5 * m.diffuse);
}

TEST(ReferenceModels, DegenerateDirectionsFallBackToTheNormal) {
    // As in the shaders: a light at the point gives l = n; l = -v gives h = n.
    const Frame frame(tiltedNormal());
    const MaterialParams m = sampleMaterial();
    const ShadingPoint point{kOrigin, frame.n};
    const glm::dvec3 v = frame.direction(0.6, 0.0);
    const SceneLighting atPoint{kOrigin + 3.0 * v, glm::dvec3(0.0), {{kOrigin, glm::dvec3(1.0)}}};
    EXPECT_NEAR(term(ShadingModel::Pbr, Term::NDotL, m, {}, point, atPoint).x, 1.0, 1e-14);

    const LitPoint opposite = litPoint(frame.n, v, -v);
    EXPECT_NEAR(term(ShadingModel::Pbr, Term::NDotH, m, {}, opposite.point, opposite.lighting).x,
                1.0, 1e-14);
    EXPECT_NEAR(term(ShadingModel::Pbr, Term::HDotV, m, {}, opposite.point, opposite.lighting).x,
                0.6, 1e-14);
}

}  // namespace
}  // namespace shadelab::reference
