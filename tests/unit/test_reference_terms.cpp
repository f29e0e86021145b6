// The individual PBR terms: normalisation of each NDF, bounds of each masking term, Fresnel
// limits and the diffuse lobes, in the style of pbrt's bsdfs_test.cpp.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "reference_test_support.hpp"
#include "shading/geometry.hpp"
#include "shading/quadrature.hpp"
#include "shading/terms.hpp"

namespace shadelab::reference {
namespace {

using test_support::Frame;
using test_support::tiltedNormal;

constexpr double kPi = std::numbers::pi;
// The NDFs that peak at 1 / (pi a^2) under the Walter correspondence (GTR1 does not).
constexpr std::array kWalterNdfs{Ndf::BlinnPhong, Ndf::Beckmann, Ndf::Ggx};

// Every term of the registry, so that a new one is tested like the others.
std::vector<Ndf> allNdfs() {
    std::vector<Ndf> all;
    for (const NdfRow& row : ndfs()) {
        all.push_back(row.id);
    }
    return all;
}
std::vector<Masking> allMaskings() {
    std::vector<Masking> all;
    for (const MaskingRow& row : maskings()) {
        all.push_back(row.id);
    }
    return all;
}

// integral over the hemisphere of D(h) (n.h) dw_h = 2 pi integral_0^(pi/2) D(cos t) cos t sin t dt.
// Quadrature: composite Gauss-Legendre with 32 nodes per panel on panels [0, w], [w, 2w],
// [2w, 4w], ... with w = a / 8. The lobe (width ~ a in theta_h) always spans several panels
// however sharp it is, and the doubling panels follow GGX's long tail out to pi / 2.
double projectedNdfArea(Ndf which, double shininess) {
    const double a = roughnessFromShininess(shininess);
    const QuadratureRule rule = gradedGaussLegendre(0.0, 0.5 * kPi, a / 8.0, 32);
    double sum = 0.0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double theta = rule.nodes[i];
        sum += rule.weights[i] * ndf(which, std::cos(theta), shininess) * std::cos(theta) *
               std::sin(theta);
    }
    return 2.0 * kPi * sum;
}

TEST(ReferenceNdf, EachNdfIsProjectedAreaNormalised) {
    // shininess 1 .. 1000 is a = 0.82 .. 0.045; 0 and 1e4 bracket that range.
    for (Ndf which : allNdfs()) {
        for (double shininess : {0.0, 1.0, 8.0, 32.0, 256.0, 1000.0, 1e4}) {
            const double area = projectedNdfArea(which, shininess);
            EXPECT_NEAR(area, 1.0, 1e-3)
                << "ndf " << static_cast<int>(which) << " shininess " << shininess;
            // The quadrature resolves every lobe to ~1e-13; a much tighter bound catches
            // a slightly wrong normalisation constant that 1e-3 would let through.
            EXPECT_NEAR(area, 1.0, 1e-12)
                << "ndf " << static_cast<int>(which) << " shininess " << shininess;
        }
    }
}

TEST(ReferenceNdf, PeaksAgreeUnderTheWalterCorrespondence) {
    // With a = sqrt(2 / (alpha_p + 2)) every NDF peaks at 1 / (pi a^2) = (alpha_p + 2) / (2 pi).
    for (double shininess : {0.0, 1.0, 32.0, 1000.0}) {
        const double peak = (shininess + 2.0) / (2.0 * kPi);
        for (Ndf which : kWalterNdfs) {
            EXPECT_NEAR(ndf(which, 1.0, shininess), peak, 1e-12 * peak);
        }
    }
}

TEST(ReferenceNdf, Gtr1IsContinuousThroughItsUniformLimit) {
    // At a = 1 (alpha_p = 0) GTR1 is the uniform 1 / pi; (a^2 - 1) / ln(a^2) must approach
    // its limit 1 without the 0 / 0 of the literal formula.
    EXPECT_DOUBLE_EQ(ndfGtr1(0.3, 1.0), 1.0 / kPi);
    for (double a : {1.0 - 1e-12, 1.0 - 1e-8, 1.0 - 1e-4}) {
        const double x = a * a - 1.0;
        const double series = (1.0 + x / 2.0 - x * x / 12.0) / (kPi * (1.0 + x * 0.09));
        EXPECT_NEAR(ndfGtr1(0.3, a), series, 1e-12) << a;
    }
    // Its tail is heavier than GGX's at equal a: the point of the distribution.
    EXPECT_GT(ndfGtr1(0.2, 0.1), ndfGgx(0.2, 0.1));
}

TEST(ReferenceNdf, ZeroBelowTheSurfaceExceptTheConstantLobe) {
    for (double nDotH : {0.0, -1e-12, -0.5, -1.0}) {
        EXPECT_EQ(ndfBeckmann(nDotH, 0.3), 0.0);
        EXPECT_EQ(ndfGgx(nDotH, 0.3), 0.0);
        EXPECT_EQ(ndfGtr1(nDotH, 0.3), 0.0);
        EXPECT_EQ(ndfBlinnPhong(nDotH, 32.0), 0.0);
        // alpha_p = 0 with the README's 0^0 = 1: the lobe is the constant 1 / pi.
        EXPECT_DOUBLE_EQ(ndfBlinnPhong(nDotH, 0.0), 1.0 / kPi);
    }
}

TEST(ReferenceNdf, HandValues) {
    // Blinn-Phong, alpha_p = 8, n.h = 0.9: 10 / (2 pi) 0.9^8.
    EXPECT_NEAR(ndfBlinnPhong(0.9, 8.0), 10.0 / (2.0 * kPi) * 0.43046721, 1e-14);
    // Beckmann, a = 0.5, n.h = 0.8: tan^2 = 0.5625, exp(-2.25) / (pi 0.25 0.4096).
    EXPECT_NEAR(ndfBeckmann(0.8, 0.5), std::exp(-2.25) / (kPi * 0.25 * 0.4096), 1e-14);
    // GGX, a = 0.5, n.h = 0.8: 0.25 / (pi (0.64 (-0.75) + 1)^2) = 0.25 / (pi 0.2704).
    EXPECT_NEAR(ndfGgx(0.8, 0.5), 0.25 / (kPi * 0.2704), 1e-14);
    // GTR1, a = 0.5, n.h = 0.8: (0.25 - 1) / (pi ln(0.25) (1 - 0.75 0.64)) = 0.75 / (pi ln 4 0.52).
    EXPECT_NEAR(ndfGtr1(0.8, 0.5), 0.75 / (kPi * std::log(4.0) * 0.52), 1e-14);
    EXPECT_DOUBLE_EQ(roughnessFromShininess(0.0), 1.0);
    EXPECT_DOUBLE_EQ(roughnessFromShininess(6.0), 0.5);
}

// Every pair (v, l) of a grid over the hemisphere and below it, grazing angles included.
std::vector<Dots> directionGrid() {
    const Frame frame(tiltedNormal());
    const std::vector<double> cosines{-0.5, 0.0, 1e-12, 1e-6, 0.01,  0.1,
                                      0.3,  0.5, 0.7,   0.9,  0.999, 1.0};
    const std::vector<double> azimuths{0.0, 0.25 * kPi, 0.5 * kPi, 0.75 * kPi, kPi - 1e-6, kPi};
    std::vector<Dots> grid;
    for (double cv : cosines) {
        for (double cl : cosines) {
            for (double phi : azimuths) {
                grid.push_back(
                    dotProducts(frame.n, frame.direction(cv, 0.0), frame.direction(cl, phi)));
            }
        }
    }
    return grid;
}

TEST(ReferenceMasking, StaysInUnitIntervalOverDirectionGrid) {
    const std::vector<Dots> grid = directionGrid();
    for (Masking which : allMaskings()) {
        for (double shininess : {0.0, 1.0, 32.0, 1000.0, 1e6}) {
            for (const Dots& d : grid) {
                const double g = masking(which, d, shininess);
                ASSERT_GE(g, 0.0) << "masking " << static_cast<int>(which) << " n.v " << d.nDotV
                                  << " n.l " << d.nDotL;
                ASSERT_LE(g, 1.0) << "masking " << static_cast<int>(which) << " n.v " << d.nDotV
                                  << " n.l " << d.nDotL;
            }
        }
    }
}

TEST(ReferenceMasking, IsOneAtNormalIncidence) {
    const glm::dvec3 n = tiltedNormal();
    const Dots d = dotProducts(n, n, n);
    for (Masking which : allMaskings()) {
        for (double shininess : {0.0, 1.0, 32.0, 1000.0, 1e6}) {
            EXPECT_NEAR(masking(which, d, shininess), 1.0, 1e-15);
        }
    }
}

TEST(ReferenceMasking, SmithGgxEqualsTheLambdaForm) {
    // The implementation uses an algebraically equal form; check it against Heitz's
    // 1 / (1 + Lambda(v) + Lambda(l)) written out literally, where that is well conditioned.
    const auto lambda = [](double nDotW, double a) {
        const double tan2 = (1.0 - nDotW * nDotW) / (nDotW * nDotW);
        return (-1.0 + std::sqrt(1.0 + a * a * tan2)) / 2.0;
    };
    for (double a : {0.045, 0.2, 0.5, 0.8, 1.0}) {
        for (double nv : {0.05, 0.2, 0.5, 0.8, 1.0}) {
            for (double nl : {0.05, 0.3, 0.6, 0.95}) {
                const double literal = 1.0 / (1.0 + lambda(nv, a) + lambda(nl, a));
                EXPECT_NEAR(maskingSmithGgx(nv, nl, a), literal, 1e-13)
                    << "a " << a << " n.v " << nv << " n.l " << nl;
            }
        }
    }
}

TEST(ReferenceMasking, HandValues) {
    // min(1, 2 0.8 0.3 / 0.6, 2 0.8 0.9 / 0.6) = min(1, 0.8, 2.4).
    EXPECT_NEAR(maskingCookTorrance(0.8, 0.3, 0.9, 0.6), 0.8, 1e-15);
    // ... and the light-side ratio when it is the smaller.
    EXPECT_NEAR(maskingCookTorrance(0.8, 0.9, 0.3, 0.6), 0.8, 1e-15);
    EXPECT_EQ(maskingCookTorrance(0.9, 0.9, 0.9, 0.6), 1.0);
    // k = 0.25: G1(0.5) = 0.5 / (0.5 0.75 + 0.25) = 0.8, G1(1) = 1.
    EXPECT_NEAR(maskingSchlickGgx(0.5, 1.0, 0.5), 0.8, 1e-15);
    EXPECT_NEAR(maskingSchlickGgx(0.5, 0.5, 0.5), 0.64, 1e-15);
}

TEST(ReferenceMasking, ZeroWhenEitherSideFacesAway) {
    for (double back : {0.0, -0.3}) {
        EXPECT_EQ(maskingCookTorrance(0.9, back, 0.5, 0.7), 0.0);
        EXPECT_EQ(maskingCookTorrance(0.9, 0.5, back, 0.7), 0.0);
        EXPECT_EQ(maskingSmithGgx(back, 0.5, 0.3), 0.0);
        EXPECT_EQ(maskingSmithGgx(0.5, back, 0.3), 0.0);
        EXPECT_EQ(maskingSchlickGgx(back, 0.5, 0.3), 0.0);
        EXPECT_EQ(maskingSchlickGgx(0.5, back, 0.3), 0.0);
    }
}

TEST(ReferenceFresnel, EqualsBaseReflectivityAtNormalIncidence) {
    for (const glm::dvec3 f0 :
         {glm::dvec3(0.04), glm::dvec3(0.9, 0.6, 0.2), glm::dvec3(1.0), glm::dvec3(0.0)}) {
        EXPECT_EQ(fresnelSchlick(f0, 1.0), f0);
    }
}

TEST(ReferenceFresnel, GoesToOneAtGrazingIncidence) {
    const glm::dvec3 f0(0.04, 0.5, 0.95);
    EXPECT_LT(test_support::maxAbsDifference(fresnelSchlick(f0, 0.0), glm::dvec3(1.0)), 1e-15);
    EXPECT_LT(test_support::maxAbsDifference(fresnelSchlick(f0, 1e-9), glm::dvec3(1.0)), 1e-8);
    // Monotone on the way there.
    glm::dvec3 previous = fresnelSchlick(f0, 1.0);
    for (double c = 0.95; c >= 0.0; c -= 0.05) {
        const glm::dvec3 f = fresnelSchlick(f0, c);
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(f, previous))) << "h.v " << c;
        previous = f;
    }
    // (1 - 0.5)^5 = 1 / 32.
    EXPECT_NEAR(fresnelSchlick(glm::dvec3(0.04), 0.5).x, 0.04 + 0.96 / 32.0, 1e-15);
}

TEST(ReferenceFresnel, BaseReflectivityBlendsDielectricAndMetal) {
    const glm::dvec3 cMat(0.9, 0.5, 0.1);
    EXPECT_EQ(baseReflectivity(cMat, 0.0), glm::dvec3(0.04));
    EXPECT_EQ(baseReflectivity(cMat, 1.0), cMat);
    const glm::dvec3 half = baseReflectivity(cMat, 0.5);
    EXPECT_NEAR(half.x, 0.47, 1e-15);
    EXPECT_NEAR(half.y, 0.27, 1e-15);
    EXPECT_NEAR(half.z, 0.07, 1e-15);
}

TEST(ReferenceDiffuse, LambertIsTheLightFresnelLeaves) {
    const glm::dvec3 cMat(0.8, 0.4, 0.2);
    const glm::dvec3 f(0.1, 0.2, 0.5);
    const glm::dvec3 d = diffuseLambert(cMat, f, 0.25);
    EXPECT_NEAR(d.x, 0.8 / kPi * 0.9 * 0.75, 1e-15);
    EXPECT_NEAR(d.y, 0.4 / kPi * 0.8 * 0.75, 1e-15);
    EXPECT_NEAR(d.z, 0.2 / kPi * 0.5 * 0.75, 1e-15);
}

TEST(ReferenceDiffuse, BurleyHandValues) {
    const glm::dvec3 cMat(1.0, 0.5, 0.25);
    // Normal incidence on both sides: both factors are 1 whatever F_D90 is.
    EXPECT_LT(
        test_support::maxAbsDifference(diffuseBurley(cMat, 1.0, 1.0, 1.0, 0.3, 0.0), cMat / kPi),
        1e-16);
    // a = 0.25 so r = 0.5; l.h = 0.8: F_D90 = 0.5 + 2 0.5 0.64 = 1.14. n.l = n.v = 0.5:
    // each factor is 1 + 0.14 / 32; metalness 0.5 halves the lobe.
    const double factor = 1.0 + 0.14 / 32.0;
    EXPECT_NEAR(diffuseBurley(cMat, 0.5, 0.5, 0.8, 0.25, 0.5).x, 1.0 / kPi * factor * factor * 0.5,
                1e-15);
    // Smooth surface at grazing light: F_D90 = 0.5 + 2 0.1 0.0 = 0.5 darkens towards 1/2.
    EXPECT_NEAR(diffuseBurley(cMat, 0.0, 1.0, 0.0, 0.01, 0.0).x, 0.5 / kPi, 1e-15);
}

TEST(ReferenceDiffuse, BurleyStaysNonNegativeForBackFacingView) {
    // The cosines are clamped: with the raw n.v = -1, (1 - n.v)^5 = 32 would make the view
    // factor 1 + (0.5 - 1) 32 = -15 on a smooth surface.
    const glm::dvec3 d = diffuseBurley(glm::dvec3(1.0), 0.5, -1.0, 0.0, 0.01, 0.0);
    EXPECT_GE(d.x, 0.0);
    EXPECT_NEAR(d.x, 1.0 / kPi * (1.0 - 0.5 / 32.0) * 0.5, 1e-15);
}

TEST(ReferenceDiffuse, MetalsHaveNone) {
    EXPECT_EQ(diffuseLambert(glm::dvec3(0.7), glm::dvec3(0.3), 1.0), glm::dvec3(0.0));
    EXPECT_EQ(diffuseBurley(glm::dvec3(0.7), 0.4, 0.6, 0.9, 0.5, 1.0), glm::dvec3(0.0));
}

}  // namespace
}  // namespace shadelab::reference
