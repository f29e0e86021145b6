// Multiple-scattering compensation (Kulla-Conty) in the CPU reference: the closed forms it
// rests on, its tables against the exact albedo, reciprocity, and the white furnace.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference_test_support.hpp"
#include "shading/albedo.hpp"
#include "shading/brdf.hpp"
#include "shading/multiscatter.hpp"

namespace shadelab::reference {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr PbrTerms kGgxSmith{Ndf::Ggx, Masking::SmithGgx, DiffuseTerm::Lambert, true};

MaterialParams whiteMetal(double shininess) {
    return test_support::whiteMaterial(1.0, shininess);
}

TEST(ReferenceMultiscatter, GgxWithSmithAtRoughnessOneHasItsClosedFormAlbedo) {
    // a = 1: D = 1 / pi and, at v = n, G = 2 (n.l) / (1 + n.l), so E(1) = 1 - ln 2.
    const double a = 1.0;
    EXPECT_NEAR(singleScatterAlbedo(kGgxSmith, 1.0, a), 1.0 - std::log(2.0), 1e-6);
}

TEST(ReferenceMultiscatter, TablesHoldTheExactAlbedoAtTheirNodes) {
    const int n = kAlbedoTableSize - 1;
    PbrTerms single = kGgxSmith;
    single.multiscatter = false;
    for (const int j : {20, 40}) {
        const double a = double(j) / n;
        const double shininess = 2.0 / (a * a) - 2.0;
        for (const int i : {8, 32, 63}) {
            const double mu = double(i) / n;
            const double exact =
                directionalAlbedo(ShadingModel::PbrCustom, whiteMetal(shininess), single, mu)
                    .specular.x;
            EXPECT_NEAR(singleScatterAlbedo(kGgxSmith, mu, a), exact, 1e-9) << i << ", " << j;
        }
    }
}

TEST(ReferenceMultiscatter, FresnelOfTheBouncesIsOneForAWhiteMetalAndBelowAverageElse) {
    for (const double eAverage : {0.3, 0.7, 0.99}) {
        const glm::dvec3 white = multiScatterFresnel(glm::dvec3(1.0), eAverage);
        EXPECT_NEAR(white.x, 1.0, 1e-15);
        // F_ms / F_avg = F_avg E_avg / (1 - F_avg (1 - E_avg)) < 1 for F_avg < 1.
        const double f0 = 0.04;
        const double fAverage = f0 + (1.0 - f0) / 21.0;
        const double dielectric = multiScatterFresnel(glm::dvec3(f0), eAverage).x;
        EXPECT_GT(dielectric, 0.0);
        EXPECT_LT(dielectric, fAverage);
    }
}

TEST(ReferenceMultiscatter, LobeIsReciprocalAndZeroBelowTheHorizon) {
    const test_support::Frame frame(test_support::tiltedNormal());
    MaterialParams m = whiteMetal(4.0);
    m.diffuse = {0.9, 0.6, 0.3};
    const glm::dvec3 v = frame.direction(0.3, 0.4);
    const glm::dvec3 l = frame.direction(0.8, 2.5);
    const glm::dvec3 forward = multiScatterBrdf(m, kGgxSmith, frame.n, v, l);
    const glm::dvec3 backward = multiScatterBrdf(m, kGgxSmith, frame.n, l, v);
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_GT(forward[ch], 0.0);
        EXPECT_NEAR(forward[ch], backward[ch], 1e-15);
    }
    const glm::dvec3 below = frame.direction(-0.2, 1.0);
    EXPECT_EQ(multiScatterBrdf(m, kGgxSmith, frame.n, v, below), glm::dvec3(0.0));
}

TEST(ReferenceMultiscatter, RoughWhiteMetalsReflectEverythingInTheFurnace) {
    PbrTerms single = kGgxSmith;
    single.multiscatter = false;
    for (const double shininess : {0.0, 8.0}) {
        for (const double nDotV : {0.1, 0.5, 1.0}) {
            const MaterialParams m = whiteMetal(shininess);
            const double lost =
                1.0 - directionalAlbedo(ShadingModel::PbrCustom, m, single, nDotV).total().x;
            const double total =
                directionalAlbedo(ShadingModel::PbrCustom, m, kGgxSmith, nDotV).total().x;
            EXPECT_GT(lost, shininess == 0.0 ? 0.1 : 0.01) << shininess << ", " << nDotV;
            EXPECT_NEAR(total, 1.0, 1e-3) << "shininess " << shininess << ", n.v " << nDotV;
        }
    }
}

TEST(ReferenceMultiscatter, LobeIntegratesToItsAlbedo) {
    // multiScatterAlbedo integrates in n.l on the tables' panels; brute force over the
    // hemisphere (midpoint rule in n.l and azimuth) agrees.
    MaterialParams m = whiteMetal(2.0);
    m.diffuse = {0.9, 0.6, 0.3};
    const glm::dvec3 n{0.0, 0.0, 1.0};
    const double nDotV = 0.6;
    const glm::dvec3 v{std::sqrt(1.0 - nDotV * nDotV), 0.0, nDotV};
    const int steps = 400;
    glm::dvec3 sum(0.0);
    for (int i = 0; i < steps; ++i) {
        const double mu = (i + 0.5) / steps;
        for (int k = 0; k < 8; ++k) {
            const double phi = 2.0 * kPi * (k + 0.5) / 8.0;
            const double s = std::sqrt(1.0 - mu * mu);
            const glm::dvec3 l{s * std::cos(phi), s * std::sin(phi), mu};
            sum += multiScatterBrdf(m, kGgxSmith, n, v, l) * mu * (2.0 * kPi / 8.0) / double(steps);
        }
    }
    const glm::dvec3 albedo = multiScatterAlbedo(m, kGgxSmith, nDotV);
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_NEAR(sum[ch], albedo[ch], 1e-5 * albedo[ch] + 1e-7);
    }
}

}  // namespace
}  // namespace shadelab::reference
