#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "shading/registry.hpp"
#include "shading/types.hpp"

// Directional albedo rho(v) = integral over the hemisphere of f_r(v, l) (n.l) dw_l, per
// channel: the fraction of light from direction v that the surface reflects. A BRDF that
// conserves energy has rho <= 1 for every v (the "white furnace" test).
namespace shadelab::reference {

// Resolution of the integration. With the defaults the absolute error stays below 2e-7 for
// both models, every PBR term choice, metalness 0 and 1, shininess 0 to 1000 and n.v from 0
// to 1 (measured against four times the nodes in every direction); about 2 ms per albedo.
struct AlbedoOptions {
    int specularThetaNodesPerPanel = 12;  // on each graded panel of theta_h
    int specularPhiNodes = 24;            // on each smooth piece of a theta_h ring
    int diffuseNodes = 32;                // in each of theta_l and phi_l
};

struct Albedo {
    glm::dvec3 diffuse{0.0};   // of the diffuse lobe
    glm::dvec3 specular{0.0};  // of the specular lobe
    glm::dvec3 total() const { return diffuse + specular; }
};

// rho at cos theta_v = nDotV in [0, 1]. The specular lobe is integrated over the half vector
// h (dw_l = 4 (v.h) dw_h), so its peak stays resolved however sharp; the diffuse lobe over l.
Albedo directionalAlbedo(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                         double nDotV, const AlbedoOptions& options = {});

struct AlbedoSample {
    double nDotV = 0.0;
    double shininess = 0.0;
    Albedo albedo;
};

// rho for every shininess (outer loop) and nDotV (inner loop) pair; `material.shininess` is
// replaced by each value in turn. Meant for plotting albedo curves, one per shininess.
std::vector<AlbedoSample> albedoTable(ShadingModel model, const MaterialParams& material,
                                      const PbrTerms& terms, std::span<const double> nDotVs,
                                      std::span<const double> shininesses,
                                      const AlbedoOptions& options = {});

}  // namespace shadelab::reference
