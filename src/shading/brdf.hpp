#pragma once

#include <glm/glm.hpp>

#include "shading/registry.hpp"
#include "shading/types.hpp"

// The BRDFs f_r(v, l) of the shading models, split into the diffuse and specular lobes that
// the debug views show separately. n, v, l are unit world-space vectors; v and l point away
// from the surface. The lobes are not multiplied by (n.l)+; shade() does that.
namespace shadelab::reference {

// ---- Modified Blinn-Phong: c_diff / pi + (alpha_p + 2) / 8 (n.h)+^alpha_p c_spec ----

// c_diff / pi: the energy-normalised Lambert lobe.
glm::dvec3 blinnPhongDiffuseBrdf(const MaterialParams& material);
// (alpha_p + 2) / 8 (n.h)+^alpha_p c_spec, with 0^0 = 1: the highlight exactly as the spec
// writes it (its factor carries no 1 / pi).
glm::dvec3 blinnPhongSpecularBrdf(const MaterialParams& material, const glm::dvec3& n,
                                  const glm::dvec3& v, const glm::dvec3& l);

// ---- PBR: f_r = L_diffuse + D F G / (4 (n.v)+ (n.l)+) ----

// L_diffuse: Lambert c_mat / pi (1 - F)(1 - M), or Burley's lobe times (1 - M).
glm::dvec3 pbrDiffuseBrdf(const MaterialParams& material, const PbrTerms& terms,
                          const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l);
// D F G / (4 (n.v)+ (n.l)+), defined as 0 where (n.v)+ or (n.l)+ is 0 (0 / 0 there); plus
// the multiple-scattering lobe (multiscatter.hpp) where `terms.multiscatter`.
glm::dvec3 pbrSpecularBrdf(const MaterialParams& material, const PbrTerms& terms,
                           const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l);

// ---- The models, as the README's equations state them ----

// The terms each model evaluates, stated here from the README and not taken from the
// renderer's registry rows, so that the GPU tests check the renderer's choice of terms instead
// of sharing it: "pbr" is the Blinn-Phong NDF, Cook-Torrance masking and Lambert
// (1 - F)(1 - M) diffuse (Fresnel is always Schlick's on h.v); "pbr-custom" evaluates
// `chosen`; "blinn-phong" has no microfacet terms (the result is then unused).
PbrTerms termsOfModel(ShadingModel model, const PbrTerms& chosen);

// Any model; `terms` is read only by pbr-custom.

glm::dvec3 diffuseBrdf(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                       const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l);
glm::dvec3 specularBrdf(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                        const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l);
glm::dvec3 brdf(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l);

}  // namespace shadelab::reference
