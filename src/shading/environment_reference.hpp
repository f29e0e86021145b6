#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "scene/environment.hpp"
#include "shading/registry.hpp"
#include "shading/types.hpp"

namespace shadelab::reference {

// The environment's whole contribution to L_o at a surface point, the integral over the
// sphere of L(l) f_r(v, l) (n.l)+ dl with L the map filtered bilinearly (as the skybox shows
// it), turned by `rotationDegrees` about +Y and scaled by `intensity`. Estimated by
// stratified Monte Carlo: one uniformly jittered sample inside every texel of the map
// (kEnvironmentWidth x kEnvironmentHeight = 524288 samples), weighted by its solid angle, so
// a small bright sun is never missed. `seed` picks the jitter. n, v: unit, world space.
glm::dvec3 environmentReference(ShadingModel model, const MaterialParams& material,
                                const PbrTerms& terms, const glm::dvec3& n, const glm::dvec3& v,
                                const EnvironmentMap& map, double rotationDegrees, double intensity,
                                std::uint32_t seed = 1);

}  // namespace shadelab::reference
