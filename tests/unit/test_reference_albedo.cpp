// Directional albedo rho(v) = integral f_r(v, l) (n.l) dw_l: the quadrature it rests on, checks
// of the integrator against closed forms and brute force, the white furnace, and the measured
// albedo of the spec's dielectric.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference_test_support.hpp"
#include "shading/albedo.hpp"
#include "shading/brdf.hpp"
#include "shading/quadrature.hpp"

namespace shadelab::reference {
namespace {

using test_support::allPbrTerms;
using test_support::describe;
using test_support::whiteMaterial;

constexpr double kPi = std::numbers::pi;

TEST(ReferenceQuadrature, GaussLegendreIsExactForPolynomialsUpToDegree2nMinus1) {
    for (int n : {1, 2, 5, 12, 24}) {
        const QuadratureRule rule = gaussLegendre(n, 0.5, 2.0);
        for (int degree = 0; degree <= 2 * n - 1; ++degree) {
            double sum = 0.0;
            for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
                sum += rule.weights[i] * std::pow(rule.nodes[i], degree);
            }
            const double exact =
                (std::pow(2.0, degree + 1) - std::pow(0.5, degree + 1)) / (degree + 1);
            EXPECT_NEAR(sum, exact, 1e-13 * exact) << "n " << n << " degree " << degree;
        }
    }
}

TEST(ReferenceQuadrature, CompositeRulesCoverTheirInterval) {
    const std::array<double, 3> breakpoints{0.3, -1.0, 0.3000001};
    const QuadratureRule graded = gradedGaussLegendre(0.0, 1.5, 0.01, 8, breakpoints);
    // Ends .01, .02, ..., 1.28, 1.5 and the two breakpoints inside: 11 panels.
    EXPECT_EQ(graded.nodes.size(), 11u * 8u);
    double length = 0.0;
    for (std::size_t i = 0; i < graded.nodes.size(); ++i) {
        length += graded.weights[i];
        EXPECT_GT(graded.nodes[i], 0.0);
        EXPECT_LT(graded.nodes[i], 1.5);
        if (i > 0) {
            EXPECT_GT(graded.nodes[i], graded.nodes[i - 1]);
        }
    }
    EXPECT_NEAR(length, 1.5, 1e-14);
    // A kinked integrand, exact once split at the kink: integral_0^2 |x - 0.7| dx.
    const std::array<double, 1> kink{0.7};
    const QuadratureRule split = piecewiseGaussLegendre(0.0, 2.0, kink, 2);
    double sum = 0.0;
    for (std::size_t i = 0; i < split.nodes.size(); ++i) {
        sum += split.weights[i] * std::abs(split.nodes[i] - 0.7);
    }
    EXPECT_NEAR(sum, 0.5 * 0.7 * 0.7 + 0.5 * 1.3 * 1.3, 1e-14);
}

TEST(ReferenceAlbedo, LambertLobeReflectsItsColour) {
    // integral c / pi (n.l) dw_l = c for every view.
    MaterialParams m;
    m.diffuse = {0.9, 0.5, 0.1};
    for (double nDotV : {0.0, 0.1, 0.5, 1.0}) {
        const Albedo a = directionalAlbedo(ShadingModel::BlinnPhong, m, {}, nDotV);
        EXPECT_LT(test_support::maxAbsDifference(a.diffuse, m.diffuse), 1e-14) << nDotV;
    }
}

TEST(ReferenceAlbedo, BlinnPhongHighlightMatchesClosedFormAtNormalIncidence) {
    // v = n: l = reflect(v, h) has theta_l = 2 theta_h and dw_l = 4 cos theta_h dw_h, so
    // rho = (alpha + 2) / 8 2 pi integral_0^(pi/4) cos^alpha t cos 2t 4 cos t sin t dt
    //     = (alpha + 2) pi [2 u^(alpha+4) / (alpha+4) - u^(alpha+2) / (alpha+2)] from 1/sqrt2 to 1.
    for (double alpha : {0.0, 1.0, 32.0, 1000.0}) {
        const auto antiderivative = [alpha](double u) {
            return 2.0 * std::pow(u, alpha + 4.0) / (alpha + 4.0) -
                   std::pow(u, alpha + 2.0) / (alpha + 2.0);
        };
        const double expected =
            (alpha + 2.0) * kPi * (antiderivative(1.0) - antiderivative(1.0 / std::sqrt(2.0)));
        const Albedo a =
            directionalAlbedo(ShadingModel::BlinnPhong, whiteMaterial(0.0, alpha), {}, 1.0);
        EXPECT_NEAR(a.specular.x, expected, 1e-10) << "alpha " << alpha;
    }
}

// The same specular integral taken directly over l, with no change of variables: plain
// Gauss-Legendre in theta_l and phi_l, good for broad lobes only.
double bruteForceSpecularAlbedo(const MaterialParams& m, const PbrTerms& terms, double nDotV) {
    const glm::dvec3 n(0.0, 0.0, 1.0);
    const glm::dvec3 v(std::sqrt(1.0 - nDotV * nDotV), 0.0, nDotV);
    const QuadratureRule theta = gaussLegendre(160, 0.0, 0.5 * kPi);
    const QuadratureRule phi = gaussLegendre(160, 0.0, kPi);
    double sum = 0.0;
    for (std::size_t i = 0; i < theta.nodes.size(); ++i) {
        for (std::size_t j = 0; j < phi.nodes.size(); ++j) {
            const double s = std::sin(theta.nodes[i]);
            const glm::dvec3 l(s * std::cos(phi.nodes[j]), s * std::sin(phi.nodes[j]),
                               std::cos(theta.nodes[i]));
            sum +=
                theta.weights[i] * phi.weights[j] * pbrSpecularBrdf(m, terms, n, v, l).x * l.z * s;
        }
    }
    return 2.0 * sum;
}

TEST(ReferenceAlbedo, HalfVectorIntegralAgreesWithBruteForceOverL) {
    for (const PbrTerms& terms : allPbrTerms()) {
        if (terms.diffuse != DiffuseTerm::Lambert) {
            continue;  // the specular lobe does not depend on the diffuse choice
        }
        for (double shininess : {1.0, 8.0}) {
            const MaterialParams m = whiteMaterial(1.0, shininess);
            for (double nDotV : {0.3, 0.8}) {
                const double expected = bruteForceSpecularAlbedo(m, terms, nDotV);
                // Cook-Torrance's kinks limit the brute force to about 1e-5.
                const double tolerance = terms.masking == Masking::CookTorrance ? 5e-5 : 1e-7;
                EXPECT_NEAR(directionalAlbedo(ShadingModel::PbrCustom, m, terms, nDotV).specular.x,
                            expected, tolerance)
                    << describe(terms) << " shininess " << shininess << " n.v " << nDotV;
            }
        }
    }
}

TEST(ReferenceAlbedo, DefaultResolutionIsAccurateToOneInAMillion) {
    // Against twice the nodes in every direction, on the hardest cases: grazing views, the
    // broadest and the sharpest lobes, Cook-Torrance's kinks. Over the whole furnace grid the
    // worst difference to four times the nodes measured 1.3e-7.
    const AlbedoOptions fine{24, 48, 64};
    const std::array<PbrTerms, 4> cases{{
        {Ndf::BlinnPhong, Masking::CookTorrance, DiffuseTerm::Lambert},
        {Ndf::Beckmann, Masking::CookTorrance, DiffuseTerm::Burley},
        {Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Burley},
        {Ndf::Ggx, Masking::SchlickGgx, DiffuseTerm::Lambert},
    }};
    for (const PbrTerms& terms : cases) {
        for (double shininess : {0.0, 1000.0}) {
            const MaterialParams m = whiteMaterial(0.0, shininess);
            for (double nDotV : {0.05, 0.3}) {
                const Albedo a = directionalAlbedo(ShadingModel::PbrCustom, m, terms, nDotV);
                const Albedo b = directionalAlbedo(ShadingModel::PbrCustom, m, terms, nDotV, fine);
                EXPECT_NEAR(a.total().x, b.total().x, 1e-6)
                    << describe(terms) << " shininess " << shininess << " n.v " << nDotV;
            }
        }
    }
}

constexpr std::array kFurnaceViews{0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0};
constexpr std::array kFurnaceShininess{1.0, 8.0, 32.0, 256.0, 1000.0};

TEST(ReferenceAlbedo, WhiteMetalPassesTheWhiteFurnace) {
    // A white metal (F = 1) reflects at most what arrives: every pairing of the Blinn-Phong,
    // Beckmann and GGX NDFs with any masking term, Schlick-GGX with the non-GGX NDFs included,
    // and GTR1 with Cook-Torrance, stays at or below 1 on this grid. The Blinn-Phong and
    // Beckmann lobes with Cook-Torrance reach 1 to rounding (1 + 3e-15) at high shininess and
    // steep views, where G = 1 over the whole lobe and the integral is exactly
    // integral D (v.h) dw_h / (n.v) = 1. The tolerance is the integration accuracy. GTR1's tail
    // is too heavy for the GGX-derived masking terms (marked as not matching it): see below.
    const auto bounded = [](const PbrTerms& terms) {
        return terms.ndf != Ndf::Gtr1 || terms.masking == Masking::CookTorrance;
    };
    for (const PbrTerms& terms : allPbrTerms()) {
        for (double shininess : kFurnaceShininess) {
            for (double nDotV : kFurnaceViews) {
                const Albedo a = directionalAlbedo(ShadingModel::PbrCustom,
                                                   whiteMaterial(1.0, shininess), terms, nDotV);
                const auto where = [&] {
                    return describe(terms) + " shininess " + std::to_string(shininess) + " n.v " +
                           std::to_string(nDotV);
                };
                EXPECT_EQ(a.diffuse, glm::dvec3(0.0)) << where();  // (1 - M) = 0
                if (bounded(terms)) {
                    EXPECT_LE(a.total().x, 1.0 + 1e-6) << where();
                    EXPECT_GT(a.total().x, 0.4) << where();  // measured minimum 0.434
                }
            }
        }
        // Sharp lobes at normal incidence lose almost nothing; GTR1's tail, which reaches
        // grazing half vectors at any shininess, loses 12 % to 16 % (0.84 measured with
        // Cook-Torrance).
        const Albedo sharp =
            directionalAlbedo(ShadingModel::PbrCustom, whiteMaterial(1.0, 1000.0), terms, 1.0);
        EXPECT_GT(sharp.total().x, terms.ndf == Ndf::Gtr1 ? 0.83 : 0.99) << describe(terms);
    }
}

TEST(ReferenceAlbedo, Gtr1WithGgxMaskingIsNotEnergyConserving) {
    // Why smith-ggx and schlick-ggx are marked "not the matching masking function" for GTR1:
    // with them a white metal reflects up to 2.3 times what arrives at grazing views.
    for (const Masking masking : {Masking::SmithGgx, Masking::SchlickGgx}) {
        const Albedo a = directionalAlbedo(ShadingModel::PbrCustom, whiteMaterial(1.0, 256.0),
                                           {Ndf::Gtr1, masking, DiffuseTerm::Lambert}, 0.05);
        EXPECT_GT(a.total().x, 1.5) << rowOf(masking).name;
        EXPECT_FALSE(maskingMatches(masking, Ndf::Gtr1));
    }
}

TEST(ReferenceAlbedo, SpecDielectricGainsEnergyAtGrazingViews) {
    // The README's "pbr" terms with M = 0, c_mat = 1: Lambert (1 - F) plus a Cook-Torrance
    // lobe whose V-cavity G lets the grazing specular reflect more than the diffuse gives
    // up. Expected about 1.27 (shininess 32) and 1.49 (shininess 1000) at n.v = 0.1.
    const PbrTerms spec = termsOfModel(ShadingModel::Pbr, {});
    EXPECT_NEAR(directionalAlbedo(ShadingModel::Pbr, whiteMaterial(0.0, 32.0), spec, 0.1).total().x,
                1.27, 0.01);
    EXPECT_NEAR(
        directionalAlbedo(ShadingModel::Pbr, whiteMaterial(0.0, 1000.0), spec, 0.1).total().x, 1.49,
        0.01);
    // At normal incidence it does conserve energy.
    for (double shininess : kFurnaceShininess) {
        EXPECT_LE(directionalAlbedo(ShadingModel::Pbr, whiteMaterial(0.0, shininess), spec, 1.0)
                      .total()
                      .x,
                  1.0)
            << shininess;
    }
}

TEST(ReferenceAlbedo, SpecDielectricMeasuredValues) {
    // Measured with the default resolution (accurate to ~1e-7); (diffuse, specular) parts.
    struct Pin {
        double nDotV, shininess, diffuse, specular;
    };
    const std::array<Pin, 6> pins{{
        {0.1, 32.0, 0.939835, 0.327737},
        {0.1, 1000.0, 0.939835, 0.550579},
        {0.05, 1000.0, 0.936589, 0.661998},
        {0.5, 32.0, 0.955241, 0.067782},
        {1.0, 32.0, 0.959921, 0.039951},
        {1.0, 1.0, 0.959921, 0.020183},
    }};
    for (const Pin& pin : pins) {
        const Albedo a = directionalAlbedo(ShadingModel::Pbr, whiteMaterial(0.0, pin.shininess),
                                           PbrTerms{}, pin.nDotV);
        EXPECT_NEAR(a.diffuse.x, pin.diffuse, 1e-6) << pin.nDotV << " " << pin.shininess;
        EXPECT_NEAR(a.specular.x, pin.specular, 1e-6) << pin.nDotV << " " << pin.shininess;
    }
}

TEST(ReferenceAlbedo, BlinnPhongMeasuredValues) {
    // The spec's Blinn-Phong lobe, c_spec = 1: its (alpha + 2) / 8 factor has no 1 / pi, so at
    // normal incidence it reflects up to pi as alpha grows (the closed form above); at grazing
    // views most of a sharp lobe lies below the horizon and is cut off by (n.l)+. The diffuse
    // part is c_diff for every view. Measured with the default resolution (~1e-7), printed
    // to 6 decimals.
    struct Pin {
        double nDotV, shininess, specular;
    };
    const std::array<Pin, 9> pins{{
        {0.1, 1.0, 0.685597},
        {0.5, 1.0, 0.878409},
        {1.0, 1.0, 1.072607},
        {0.1, 32.0, 0.160077},
        {0.5, 32.0, 0.833676},
        {1.0, 32.0, 2.792528},
        {0.1, 1000.0, 0.037611},
        {0.5, 1000.0, 0.786963},
        {1.0, 1000.0, 3.129076},
    }};
    for (const Pin& pin : pins) {
        const Albedo a = directionalAlbedo(ShadingModel::BlinnPhong,
                                           whiteMaterial(0.0, pin.shininess), {}, pin.nDotV);
        EXPECT_NEAR(a.diffuse.x, 1.0, 1e-12) << pin.nDotV << " " << pin.shininess;
        EXPECT_NEAR(a.specular.x, pin.specular, 2e-6) << pin.nDotV << " " << pin.shininess;
    }
}

TEST(ReferenceAlbedo, TableListsEveryShininessThenEveryView) {
    const std::array nDotVs{0.2, 0.6, 1.0};
    const std::array shininesses{4.0, 64.0};
    const MaterialParams m = whiteMaterial(0.5, 0.0);
    const std::vector<AlbedoSample> table =
        albedoTable(ShadingModel::PbrCustom, m, PbrTerms{}, nDotVs, shininesses);
    ASSERT_EQ(table.size(), 6u);
    for (std::size_t s = 0; s < shininesses.size(); ++s) {
        for (std::size_t v = 0; v < nDotVs.size(); ++v) {
            const AlbedoSample& sample = table[s * nDotVs.size() + v];
            EXPECT_EQ(sample.shininess, shininesses[s]);
            EXPECT_EQ(sample.nDotV, nDotVs[v]);
            MaterialParams expected = m;
            expected.shininess = shininesses[s];
            EXPECT_EQ(sample.albedo.total(),
                      directionalAlbedo(ShadingModel::PbrCustom, expected, PbrTerms{}, nDotVs[v])
                          .total());
        }
    }
}

TEST(ReferenceAlbedo, RejectsViewsOutsideTheHemisphere) {
    EXPECT_THROW(directionalAlbedo(ShadingModel::Pbr, {}, {}, -0.1), std::invalid_argument);
    EXPECT_THROW(directionalAlbedo(ShadingModel::Pbr, {}, {}, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace shadelab::reference
