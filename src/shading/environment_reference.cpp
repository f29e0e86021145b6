#include "shading/environment_reference.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "shading/brdf.hpp"

namespace shadelab::reference {

glm::dvec3 environmentReference(ShadingModel model, const MaterialParams& material,
                                const PbrTerms& terms, const glm::dvec3& n, const glm::dvec3& v,
                                const EnvironmentMap& map, double rotationDegrees, double intensity,
                                std::uint32_t seed) {
    constexpr double kPi = std::numbers::pi;
    // Every model is rotation invariant: shade in the map's frame.
    const glm::dvec3 mapN = toMapFrame(n, rotationDegrees);
    const glm::dvec3 mapV = toMapFrame(v, rotationDegrees);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    // d(solid angle) = sin(theta) d(theta) d(phi) = sin(theta) 2 pi^2 du dv.
    const double uvArea = 2.0 * kPi * kPi / (double(kEnvironmentWidth) * kEnvironmentHeight);
    glm::dvec3 sum(0.0);
    for (std::uint32_t j = 0; j < kEnvironmentHeight; ++j) {
        for (std::uint32_t i = 0; i < kEnvironmentWidth; ++i) {
            const glm::dvec2 uv{(i + uniform(random)) / kEnvironmentWidth,
                                (j + uniform(random)) / kEnvironmentHeight};
            const glm::dvec3 l = equirectDirection(uv);
            const double nDotL = glm::dot(mapN, l);
            if (nDotL <= 0.0) {
                continue;
            }
            const double weight = std::sin(uv.y * kPi) * uvArea * nDotL;
            sum += sampleBilinear(map, l) * brdf(model, material, terms, mapN, mapV, l) * weight;
        }
    }
    return intensity * sum;
}

}  // namespace shadelab::reference
