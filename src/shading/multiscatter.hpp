#pragma once

#include <glm/glm.hpp>

#include "shading/registry.hpp"
#include "shading/types.hpp"

// Multiple-scattering energy compensation (Kulla and Conty, "Revisiting Physically Based
// Shading at Imageworks", SIGGRAPH 2017 course), as shaders/multiscatter.glsl evaluates it:
//   f_ms(v, l) = F_ms (1 - E(n.v)) (1 - E(n.l)) / (pi (1 - E_avg)),
//   F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)),  F_avg = F0 + (1 - F0) / 21,
// with E(mu) the single-scattering specular albedo for F = 1 and E_avg = 2 integral E mu dmu.
// The renderer reads E from its directional-albedo tables, bilinearly between nodes at
// mu = i / (N - 1) and a = j / (N - 1) (N = SL_ALBEDO_LUT_SIZE); the reference computes
// the same nodes exactly (directionalAlbedo) and interpolates them the same way, so the two
// differ only by the tables' Monte Carlo noise.
namespace shadelab::reference {

// N: the renderer's table size SL_ALBEDO_LUT_SIZE (the CPU reference does not include the
// shaders' header; src/render/environment_resources.cpp checks the two agree).
inline constexpr int kAlbedoTableSize = 64;

// E(mu) at roughness a for the NDF and masking of `terms`, interpolated from exact nodes.
double singleScatterAlbedo(const PbrTerms& terms, double mu, double a);
// E_avg at roughness a, interpolated between rows (each row's E_avg integrated exactly).
double averageSingleScatterAlbedo(const PbrTerms& terms, double a);

glm::dvec3 multiScatterFresnel(const glm::dvec3& f0, double eAverage);

// f_ms F_ms (not multiplied by (n.l)+); 0 unless n.v > 0 and n.l > 0. Reads the material's
// c_mat, metalness and shininess (a = roughnessFromShininess, clamped at 1e-3 as the shaders
// clamp it).
glm::dvec3 multiScatterBrdf(const MaterialParams& material, const PbrTerms& terms,
                            const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l);

// integral f_ms F_ms (n.l)+ dl at n.v = nDotV: the energy the lobe adds.
glm::dvec3 multiScatterAlbedo(const MaterialParams& material, const PbrTerms& terms, double nDotV);

}  // namespace shadelab::reference
