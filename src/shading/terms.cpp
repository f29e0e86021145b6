#include "shading/terms.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shadelab::reference {
namespace {

constexpr double kPi = std::numbers::pi;

// Cosines of unit vectors can exceed 1 by an ulp; terms whose bound [0, 1] must hold exactly
// (G, F) read them through this clamp. It changes no value of an exact unit-vector input.
double clampCosine(double x) {
    return std::clamp(x, 0.0, 1.0);
}

double pow5(double x) {
    const double x2 = x * x;
    return x2 * x2 * x;
}

// G1(w) of Schlick-GGX: (n.w) / ((n.w)(1 - k) + k); 0 for a back-facing w.
double schlickG1(double nDotW, double k) {
    if (!(nDotW > 0.0)) {
        return 0.0;
    }
    const double c = clampCosine(nDotW);
    return c / (c * (1.0 - k) + k);
}

}  // namespace

double roughnessFromShininess(double shininess) {
    return std::sqrt(2.0 / (shininess + 2.0));
}

double ndfBlinnPhong(double nDotH, double shininess) {
    // The (alpha_p + 2) / (2 pi) factor normalises integral D (n.h) dw_h to 1.
    return (shininess + 2.0) / (2.0 * kPi) * std::pow(positivePart(nDotH), shininess);
}

double ndfBeckmann(double nDotH, double roughness) {
    if (!(nDotH > 0.0)) {
        return 0.0;
    }
    const double a2 = roughness * roughness;
    const double cos2 = nDotH * nDotH;
    // The exponent is -tan^2(theta_h) / a^2. Once exp() underflows the lobe is 0; returning
    // early also avoids 0 / 0 where (n.h)^4 underflows too.
    const double lobe = std::exp((cos2 - 1.0) / (a2 * cos2));
    if (lobe == 0.0) {
        return 0.0;
    }
    return lobe / (kPi * a2 * cos2 * cos2);
}

double ndfGgx(double nDotH, double roughness) {
    if (!(nDotH > 0.0)) {
        return 0.0;
    }
    const double a2 = roughness * roughness;
    // >= a^2 > 0 for n.h <= 1 and a <= 1 (shininess >= 0).
    const double t = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * t * t);
}

double ndfGtr1(double nDotH, double roughness) {
    if (!(nDotH > 0.0)) {
        return 0.0;
    }
    const double x = roughness * roughness - 1.0;
    // (a^2 - 1) / ln(a^2) = x / log1p(x) keeps its precision as a -> 1, where it tends to 1.
    const double ratio = x == 0.0 ? 1.0 : x / std::log1p(x);
    return ratio / (kPi * (1.0 + x * nDotH * nDotH));
}

double ndf(Ndf which, double nDotH, double shininess) {
    return rowOf(which).reference({{.nDotH = nDotH}, shininess, roughnessFromShininess(shininess)});
}

double maskingCookTorrance(double nDotH, double nDotV, double nDotL, double vDotH) {
    // v.h > 0 for every half vector; v.h <= 0 only comes from the h = n fallback of l = -v,
    // where n.v <= 0 or n.l <= 0 makes the numerator, and so the literal ratio, 0.
    if (!(vDotH > 0.0)) {
        return 0.0;
    }
    // min(1, 2 (n.h)+ (n.v)+ / (v.h), 2 (n.h)+ (n.l)+ / (v.h)) with the common denominator
    // factored out; no division happens where the ratio would reach 1, so a tiny v.h (l close
    // to -v at grazing angles) cannot overflow.
    const double numerator =
        2.0 * positivePart(nDotH) * std::min(positivePart(nDotV), positivePart(nDotL));
    return numerator >= vDotH ? 1.0 : numerator / vDotH;
}

double maskingSmithGgx(double nDotV, double nDotL, double roughness) {
    if (!(nDotV > 0.0 && nDotL > 0.0)) {
        return 0.0;
    }
    // With Lambda(w) = (-1 + sqrt(1 + a^2 tan^2 theta_w)) / 2 and
    // tan^2 theta_w = (1 - (n.w)^2) / (n.w)^2, 1 + Lambda(v) + Lambda(l) is exactly
    // ((n.l) S(v) + (n.v) S(l)) / (2 (n.v)(n.l)) with S(w) = sqrt(a^2 + (1 - a^2)(n.w)^2).
    // This form has no -1 + sqrt(1 + x) cancellation and no tan^2 overflow at grazing angles.
    const double a2 = roughness * roughness;
    const double cv = clampCosine(nDotV);
    const double cl = clampCosine(nDotL);
    const double sv = std::sqrt(a2 + (1.0 - a2) * cv * cv);
    const double sl = std::sqrt(a2 + (1.0 - a2) * cl * cl);
    const double denominator = cl * sv + cv * sl;
    if (!(denominator > 0.0)) {
        return 0.0;  // both cosines underflowed
    }
    return 2.0 * cv * cl / denominator;
}

double maskingSchlickGgx(double nDotV, double nDotL, double roughness) {
    const double k = roughness / 2.0;
    return schlickG1(nDotV, k) * schlickG1(nDotL, k);
}

double masking(Masking which, const Dots& dots, double shininess) {
    return rowOf(which).reference({dots, shininess, roughnessFromShininess(shininess)});
}

glm::dvec3 baseReflectivity(const glm::dvec3& cMat, double metalness) {
    return (1.0 - metalness) * glm::dvec3(0.04) + metalness * cMat;
}

glm::dvec3 fresnelSchlick(const glm::dvec3& f0, double hDotV) {
    return f0 + (1.0 - f0) * pow5(1.0 - clampCosine(hDotV));
}

glm::dvec3 diffuseLambert(const glm::dvec3& cMat, const glm::dvec3& fresnel, double metalness) {
    return cMat / kPi * (1.0 - fresnel) * (1.0 - metalness);
}

glm::dvec3 diffuseBurley(const glm::dvec3& cMat, double nDotL, double nDotV, double lDotH,
                         double roughness, double metalness) {
    // Burley's "roughness" r is the square root of the GGX a (Disney's a = r^2 remapping).
    const double r = std::sqrt(roughness);
    const double fd90 = 0.5 + 2.0 * r * lDotH * lDotH;
    const double lightScatter = 1.0 + (fd90 - 1.0) * pow5(1.0 - clampCosine(nDotL));
    const double viewScatter = 1.0 + (fd90 - 1.0) * pow5(1.0 - clampCosine(nDotV));
    return cMat / kPi * (lightScatter * viewScatter * (1.0 - metalness));
}

}  // namespace shadelab::reference
