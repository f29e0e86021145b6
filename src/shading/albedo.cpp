#include "shading/albedo.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "shading/brdf.hpp"
#include "shading/multiscatter.hpp"
#include "shading/quadrature.hpp"
#include "shading/terms.hpp"

namespace shadelab::reference {
namespace {

constexpr double kPi = std::numbers::pi;

// The integrals are taken in the frame n = +z, v = (sin theta_v, 0, cos theta_v); every model
// is rotation invariant, and the integrands are then even in phi, so only phi >= 0 is
// integrated and doubled.
const glm::dvec3 kNormal{0.0, 0.0, 1.0};

// ---- Where the specular integrand is not smooth ----
//
// On a ring of fixed theta_h, with n.h = cos theta_h, the integrand depends on phi_h only
// through v.h = sin theta_v sin theta_h cos phi_h + cos theta_v cos theta_h, and
// n.l = 2 (v.h)(n.h) - n.v. The visible part of the ring (n.l > 0) ends where
// v.h = n.v / (2 n.h). Cook-Torrance's G = min(1, 2 (n.h)(n.v) / (v.h), 2 (n.h)(n.l) / (v.h))
// has kinks where the minimum changes branch, at the v.h values below. Quadrature across a
// kink converges only as O(N^-2), so the rings are split there, and theta_h is split where a
// kink enters or leaves a ring (reaches phi_h = 0, phi_h = pi or the visibility edge).

bool hasKinks(ShadingModel model, const PbrTerms& terms) {
    return model != ShadingModel::BlinnPhong &&
           termsOfModel(model, terms).masking == Masking::CookTorrance;
}

// v.h at each kink of Cook-Torrance's G on the ring n.h = cosTheta; NaN where there is none.
std::array<double, 3> cookTorranceKinks(double nDotV, double cosTheta) {
    const double q = 4.0 * cosTheta * cosTheta - 1.0;
    return {
        2.0 * cosTheta * nDotV,               // 2 (n.h)(n.v) / (v.h) = 1
        nDotV / cosTheta,                     // n.l = n.v: the two ratios cross
        q > 0.0 ? 2.0 * cosTheta * nDotV / q  // 2 (n.h)(n.l) / (v.h) = 1
                : std::numeric_limits<double>::quiet_NaN(),
    };
}

// The theta_h in (0, thetaMax) where a kink meets phi_h = 0 (v.h = cos(theta_h - theta_v)),
// phi_h = pi (v.h = cos(theta_h + theta_v)) or the visibility edge: sign changes found on a
// fine scan, then bisected to full precision.
std::vector<double> cookTorranceThetaBreakpoints(double nDotV, double thetaV, double thetaMax) {
    std::vector<double> breakpoints;
    for (std::size_t kink = 0; kink < 3; ++kink) {
        for (int boundary = 0; boundary < 3; ++boundary) {
            const auto gap = [&](double theta) {
                const double cosTheta = std::cos(theta);
                const double boundaryVDotH = boundary == 0   ? std::cos(theta - thetaV)
                                             : boundary == 1 ? std::cos(theta + thetaV)
                                                             : nDotV / (2.0 * cosTheta);
                return cookTorranceKinks(nDotV, cosTheta)[kink] - boundaryVDotH;
            };
            constexpr int kScanSteps = 512;
            double previousTheta = 0.0;
            double previousGap = gap(previousTheta);
            for (int step = 1; step <= kScanSteps; ++step) {
                const double theta = thetaMax * step / kScanSteps;
                const double currentGap = gap(theta);
                if (std::isfinite(previousGap) && std::isfinite(currentGap) &&
                    (previousGap < 0.0) != (currentGap < 0.0)) {
                    double lo = previousTheta;
                    double hi = theta;
                    const bool negativeAtLo = previousGap < 0.0;
                    for (int iteration = 0; iteration < 64; ++iteration) {
                        const double mid = 0.5 * (lo + hi);
                        ((gap(mid) < 0.0) == negativeAtLo ? lo : hi) = mid;
                    }
                    breakpoints.push_back(0.5 * (lo + hi));
                }
                previousTheta = theta;
                previousGap = currentGap;
            }
        }
    }
    return breakpoints;
}

// Gauss-Legendre over the visible azimuths [0, phiMax] of one ring, split at G's kinks.
// sinProduct = sin theta_v sin theta_h.
QuadratureRule ringRule(bool kinked, double nDotV, double cosTheta, double sinProduct,
                        double phiMax, int nodes) {
    std::vector<double> breakpoints;
    if (kinked && sinProduct > 0.0) {
        for (double vDotH : cookTorranceKinks(nDotV, cosTheta)) {
            const double cosPhi = (vDotH - nDotV * cosTheta) / sinProduct;
            if (cosPhi > -1.0 && cosPhi < 1.0) {  // false for NaN
                breakpoints.push_back(std::acos(cosPhi));
            }
        }
    }
    return piecewiseGaussLegendre(0.0, phiMax, breakpoints, nodes);
}

// ---- The two integrals ----

// Specular lobe over the half vector h = (sin theta_h cos phi_h, sin theta_h sin phi_h,
// cos theta_h), with l(h) = 2 (v.h) h - v and dw_l = 4 (v.h) dw_h:
//   rho_s = integral f_s(v, l(h)) (n.l) 4 (v.h) sin theta_h dtheta_h dphi_h over n.l > 0.
// At phi_h = 0, n.l = cos(2 theta_h - theta_v): nothing beyond
// thetaMax = (pi/2 + theta_v) / 2 is visible. At phi_h = pi, n.l = cos(2 theta_h + theta_v):
// the whole ring is visible below thetaFull = (pi/2 - theta_v) / 2. In between the visible
// azimuths are |phi_h| < acos(c), from solving n.l > 0 for cos phi_h; the integrand falls to 0
// smoothly there.
glm::dvec3 specularAlbedo(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                          const glm::dvec3& v, const AlbedoOptions& options) {
    const double nDotV = v.z;
    const double sinThetaV = v.x;
    const double thetaV = std::atan2(sinThetaV, nDotV);
    const double thetaMax = 0.5 * (0.5 * kPi + thetaV);
    const bool kinked = hasKinks(model, terms);

    // Where the ring integral is not smooth in theta_h: the visible region's edge reaching
    // phi_h = pi (thetaFull) and phi_h = 0 (thetaMax, where the ring integral vanishes like a
    // power of thetaMax - theta_h over a width ~ n.v), and Cook-Torrance's kinks entering or
    // leaving rings. Panels end at each and shrink geometrically towards it.
    std::vector<double> singular{0.5 * (0.5 * kPi - thetaV), thetaMax};
    if (kinked) {
        const std::vector<double> kinks = cookTorranceThetaBreakpoints(nDotV, thetaV, thetaMax);
        singular.insert(singular.end(), kinks.begin(), kinks.end());
    }
    std::vector<double> thetaBreakpoints = singular;
    for (double point : singular) {
        addGeometricGrading(thetaBreakpoints, point, 0.2, 3.0, 6);
    }
    // The NDF peak at theta_h = 0: panels graded from a quarter of the lobe width a, over
    // which every NDF falls off, so the peak is resolved however sharp it is.
    const QuadratureRule thetaRule =
        gradedGaussLegendre(0.0, thetaMax, 0.25 * roughnessFromShininess(material.shininess),
                            options.specularThetaNodesPerPanel, thetaBreakpoints);

    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < thetaRule.nodes.size(); ++i) {
        const double sinTheta = std::sin(thetaRule.nodes[i]);
        const double cosTheta = std::cos(thetaRule.nodes[i]);
        // n.l > 0  <=>  cos phi_h > c.
        const double sinProduct = sinThetaV * sinTheta;
        double phiMax = kPi;
        if (sinProduct > 0.0) {
            const double c = (nDotV / (2.0 * cosTheta) - nDotV * cosTheta) / sinProduct;
            phiMax = c <= -1.0 ? kPi : (c >= 1.0 ? 0.0 : std::acos(c));
        }
        if (!(phiMax > 0.0)) {
            continue;
        }
        const QuadratureRule phiRule =
            ringRule(kinked, nDotV, cosTheta, sinProduct, phiMax, options.specularPhiNodes);
        glm::dvec3 ring(0.0);
        for (std::size_t j = 0; j < phiRule.nodes.size(); ++j) {
            const double phi = phiRule.nodes[j];
            const glm::dvec3 h{sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
            const double vDotH = glm::dot(v, h);
            const glm::dvec3 l = glm::normalize(2.0 * vDotH * h - v);
            if (!(l.z > 0.0)) {
                continue;  // rounding at the visibility edge, where the integrand is 0
            }
            const glm::dvec3 f = specularBrdf(model, material, terms, kNormal, v, l);
            ring += phiRule.weights[j] * (f * (l.z * 4.0 * vDotH));
        }
        sum += thetaRule.weights[i] * sinTheta * ring;
    }
    return 2.0 * sum;
}

// Diffuse lobe over l = (sin theta_l cos phi_l, sin theta_l sin phi_l, cos theta_l):
//   rho_d = integral f_d(v, l) cos theta_l sin theta_l dtheta_l dphi_l.
// The diffuse lobes are smooth in l, so plain Gauss-Legendre converges fast.
glm::dvec3 diffuseAlbedo(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                         const glm::dvec3& v, const AlbedoOptions& options) {
    const QuadratureRule thetaRule = gaussLegendre(options.diffuseNodes, 0.0, 0.5 * kPi);
    const QuadratureRule phiRule = gaussLegendre(options.diffuseNodes, 0.0, kPi);
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < thetaRule.nodes.size(); ++i) {
        const double sinTheta = std::sin(thetaRule.nodes[i]);
        const double cosTheta = std::cos(thetaRule.nodes[i]);
        glm::dvec3 ring(0.0);
        for (std::size_t j = 0; j < phiRule.nodes.size(); ++j) {
            const double phi = phiRule.nodes[j];
            const glm::dvec3 l{sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
            ring += phiRule.weights[j] * diffuseBrdf(model, material, terms, kNormal, v, l);
        }
        sum += thetaRule.weights[i] * cosTheta * sinTheta * ring;
    }
    return 2.0 * sum;
}

}  // namespace

Albedo directionalAlbedo(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                         double nDotV, const AlbedoOptions& options) {
    if (!(nDotV >= 0.0 && nDotV <= 1.0)) {
        throw std::invalid_argument("directional albedo needs n.v in [0, 1]");
    }
    const glm::dvec3 v{std::sqrt(1.0 - nDotV * nDotV), 0.0, nDotV};
    // The multiple-scattering lobe is smooth and depends on l only through n.l: it is
    // integrated on its own, in n.l, rather than over the half vectors of the peak.
    const PbrTerms effective = termsOfModel(model, terms);
    PbrTerms single = terms;
    single.multiscatter = false;
    glm::dvec3 specular = specularAlbedo(model, material, single, v, options);
    if (model != ShadingModel::BlinnPhong && effective.multiscatter) {
        specular += multiScatterAlbedo(material, effective, nDotV);
    }
    return {diffuseAlbedo(model, material, terms, v, options), specular};
}

std::vector<AlbedoSample> albedoTable(ShadingModel model, const MaterialParams& material,
                                      const PbrTerms& terms, std::span<const double> nDotVs,
                                      std::span<const double> shininesses,
                                      const AlbedoOptions& options) {
    std::vector<AlbedoSample> table;
    table.reserve(nDotVs.size() * shininesses.size());
    MaterialParams m = material;
    for (double shininess : shininesses) {
        m.shininess = shininess;
        for (double nDotV : nDotVs) {
            table.push_back({nDotV, shininess, directionalAlbedo(model, m, terms, nDotV, options)});
        }
    }
    return table;
}

}  // namespace shadelab::reference
