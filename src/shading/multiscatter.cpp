#include "shading/multiscatter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>
#include <vector>

#include "shading/albedo.hpp"
#include "shading/quadrature.hpp"
#include "shading/terms.hpp"

namespace shadelab::reference {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kNodes = kAlbedoTableSize;

// The renderer's roughness: shaders/brdf.glsl clamps a at 1e-3.
double shaderRoughness(double shininess) {
    return std::max(roughnessFromShininess(shininess), 1e-3);
}

// Where the tables' nodes are: i / (N - 1), taken just inside at the singular ends (as
// shaders/albedo_lut.comp does).
double nodeCosine(int i) {
    return std::max(double(i) / (kNodes - 1), 1e-4);
}
double nodeRoughness(int j) {
    return std::max(double(j) / (kNodes - 1), 1e-3);
}

// E(mu) at roughness a, exactly: the specular albedo of a white metal (F0 = 1, so F = 1).
double exactSingleScatterAlbedo(const PbrTerms& terms, double mu, double a) {
    MaterialParams white;
    white.diffuse = glm::dvec3(1.0);
    white.metalness = 1.0;
    white.shininess = 2.0 / (a * a) - 2.0;
    PbrTerms single = terms;
    single.multiscatter = false;
    return directionalAlbedo(ShadingModel::PbrCustom, white, single, mu).specular.x;
}

// One row of the table: E at every node of mu, and E_avg.
struct Row {
    std::array<double, kNodes> albedo{};
    double average = 0.0;
};

Row computeRow(const PbrTerms& terms, int j) {
    Row row;
    const double a = nodeRoughness(j);
    for (int i = 0; i < kNodes; ++i) {
        row.albedo[std::size_t(i)] = exactSingleScatterAlbedo(terms, nodeCosine(i), a);
    }
    const QuadratureRule rule = gaussLegendre(24, 0.0, 1.0);
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        const double mu = rule.nodes[k];
        row.average += rule.weights[k] * 2.0 * mu * exactSingleScatterAlbedo(terms, mu, a);
    }
    return row;
}

// Rows are computed on first use (each about 90 albedo integrals) and kept.
const Row& rowOf(const PbrTerms& terms, int j) {
    static std::mutex mutex;
    static std::map<std::tuple<Ndf, Masking, int>, Row> rows;
    const std::lock_guard lock(mutex);
    const auto key = std::make_tuple(terms.ndf, terms.masking, j);
    auto found = rows.find(key);
    if (found == rows.end()) {
        found = rows.emplace(key, computeRow(terms, j)).first;
    }
    return found->second;
}

// Linear interpolation between nodes, on the texture coordinate as the sampler does it.
struct Lerp {
    int index;
    double weight;  // of index + 1
};
Lerp lerpOf(double x) {
    const double position = std::clamp(x, 0.0, 1.0) * (kNodes - 1);
    const int index = std::min(int(position), kNodes - 2);
    return {index, position - index};
}

double rowAlbedo(const Row& row, double mu) {
    const Lerp m = lerpOf(mu);
    return (1.0 - m.weight) * row.albedo[std::size_t(m.index)] +
           m.weight * row.albedo[std::size_t(m.index + 1)];
}

double normalization(double eAverage) {
    const double lost = 1.0 - eAverage;
    return lost > 1e-4 ? 1.0 / (kPi * lost) : 0.0;
}

}  // namespace

double singleScatterAlbedo(const PbrTerms& terms, double mu, double a) {
    const Lerp r = lerpOf(a);
    return (1.0 - r.weight) * rowAlbedo(rowOf(terms, r.index), mu) +
           r.weight * rowAlbedo(rowOf(terms, r.index + 1), mu);
}

double averageSingleScatterAlbedo(const PbrTerms& terms, double a) {
    const Lerp r = lerpOf(a);
    return (1.0 - r.weight) * rowOf(terms, r.index).average +
           r.weight * rowOf(terms, r.index + 1).average;
}

glm::dvec3 multiScatterFresnel(const glm::dvec3& f0, double eAverage) {
    const glm::dvec3 fAverage = f0 + (1.0 - f0) / 21.0;
    return fAverage * fAverage * eAverage / (1.0 - fAverage * (1.0 - eAverage));
}

glm::dvec3 multiScatterBrdf(const MaterialParams& material, const PbrTerms& terms,
                            const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    const double nDotV = glm::dot(n, v);
    const double nDotL = glm::dot(n, l);
    if (!(nDotV > 0.0 && nDotL > 0.0)) {
        return glm::dvec3(0.0);
    }
    const double a = shaderRoughness(material.shininess);
    const double eAverage = averageSingleScatterAlbedo(terms, a);
    const double lostV = std::max(1.0 - singleScatterAlbedo(terms, nDotV, a), 0.0);
    const double lostL = std::max(1.0 - singleScatterAlbedo(terms, nDotL, a), 0.0);
    const glm::dvec3 f0 = baseReflectivity(material.diffuse, material.metalness);
    return multiScatterFresnel(f0, eAverage) * (lostV * lostL * normalization(eAverage));
}

glm::dvec3 multiScatterAlbedo(const MaterialParams& material, const PbrTerms& terms, double nDotV) {
    if (!(nDotV > 0.0)) {
        return glm::dvec3(0.0);
    }
    const double a = shaderRoughness(material.shininess);
    const double eAverage = averageSingleScatterAlbedo(terms, a);
    const double lostV = std::max(1.0 - singleScatterAlbedo(terms, nDotV, a), 0.0);
    // 2 pi integral_0^1 (1 - E(mu))+ mu dmu: E is piecewise linear in mu between the nodes,
    // so 3 Gauss-Legendre nodes per panel integrate it exactly (but where the clamp bites).
    double integral = 0.0;
    for (int i = 0; i + 1 < kNodes; ++i) {
        const QuadratureRule rule =
            gaussLegendre(3, double(i) / (kNodes - 1), double(i + 1) / (kNodes - 1));
        for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
            const double mu = rule.nodes[k];
            integral +=
                rule.weights[k] * mu * std::max(1.0 - singleScatterAlbedo(terms, mu, a), 0.0);
        }
    }
    const glm::dvec3 f0 = baseReflectivity(material.diffuse, material.metalness);
    return multiScatterFresnel(f0, eAverage) *
           (lostV * normalization(eAverage) * 2.0 * kPi * integral);
}

}  // namespace shadelab::reference
