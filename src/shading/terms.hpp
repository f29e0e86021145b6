#pragma once

#include <glm/glm.hpp>

#include "shading/geometry.hpp"
#include "shading/registry.hpp"

// The individual terms of the PBR model, each a function of scalar dot products. Dot
// products are passed raw; each term applies the clamping its equation states.
namespace shadelab::reference {

// a = sqrt(2 / (alpha_p + 2)): the roughness whose Beckmann lobe matches the Blinn-Phong lobe
// of exponent alpha_p (Walter, Marschner, Li, Torrance, "Microfacet Models for Refraction through
// Rough Surfaces", EGSR 2007: alpha_p = 2 / a^2 - 2). Unclamped: double resolves every lobe the
// terms below can be asked for; shaders/brdf.glsl clamps a at 1e-3 (alpha_p above 2e6) for
// float, where a sharper lobe is below resolution.
double roughnessFromShininess(double shininess);

// ---- Normal distribution functions D(h); each satisfies integral D (n.h) dw_h = 1. ----

// (alpha_p + 2) / (2 pi) * (n.h)+^alpha_p, with 0^0 = 1 (std::pow).
double ndfBlinnPhong(double nDotH, double shininess);
// exp(((n.h)^2 - 1) / (a^2 (n.h)^2)) / (pi a^2 (n.h)^4) for n.h > 0, else 0 (Walter 2007).
double ndfBeckmann(double nDotH, double roughness);
// a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2) for n.h > 0, else 0 (Walter 2007, GGX).
double ndfGgx(double nDotH, double roughness);
// Berry's distribution, Burley's GTR with gamma = 1 ("Physically-Based Shading at Disney",
// SIGGRAPH 2012 course, appendix B):
// (a^2 - 1) / (pi ln(a^2) (1 + (a^2 - 1)(n.h)^2)) for n.h > 0, else 0; at a = 1 its limit 1 / pi.
double ndfGtr1(double nDotH, double roughness);
// The selected NDF, through its registry row; Beckmann, GGX and GTR1 use
// a = roughnessFromShininess(shininess).
double ndf(Ndf which, double nDotH, double shininess);

// ---- Masking-shadowing G(v, l); each lies in [0, 1]. ----

// min(1, 2 (n.h)+ (n.v)+ / (v.h), 2 (n.h)+ (n.l)+ / (v.h)) (Cook, Torrance 1982).
double maskingCookTorrance(double nDotH, double nDotV, double nDotL, double vDotH);
// 1 / (1 + Lambda(v) + Lambda(l)), height-correlated Smith for GGX (Heitz, "Understanding the
// Masking-Shadowing Function in Microfacet-Based BRDFs", JCGT 2014);
// 0 when n.v <= 0 or n.l <= 0.
double maskingSmithGgx(double nDotV, double nDotL, double roughness);
// G1(v) G1(l), G1(w) = (n.w) / ((n.w)(1 - k) + k), k = a / 2 (Karis, "Real Shading in
// Unreal Engine 4", SIGGRAPH 2013 course);
// G1(w) = 0 for n.w <= 0.
double maskingSchlickGgx(double nDotV, double nDotL, double roughness);
// The selected G, through its registry row; SmithGgx and SchlickGgx use
// a = roughnessFromShininess(shininess).
double masking(Masking which, const Dots& dots, double shininess);

// ---- Fresnel ----

// F0 = (1 - M) * 0.04 + M * c_mat: dielectrics reflect 4 % at normal incidence, metals their
// base colour.
glm::dvec3 baseReflectivity(const glm::dvec3& cMat, double metalness);
// Schlick's approximation F0 + (1 - F0)(1 - h.v)^5. h.v >= 0 for every half vector; the clamp
// to [0, 1] only guards the h = n fallback of l = -v and rounding above 1.
glm::dvec3 fresnelSchlick(const glm::dvec3& f0, double hDotV);

// ---- Diffuse lobes, both already weighted by (1 - M): metals have no diffuse. ----

// c_mat / pi (1 - F) (1 - M): the light not reflected specularly enters the surface.
glm::dvec3 diffuseLambert(const glm::dvec3& cMat, const glm::dvec3& fresnel, double metalness);
// c_mat / pi (1 + (F_D90 - 1)(1 - n.l)^5)(1 + (F_D90 - 1)(1 - n.v)^5) (1 - M),
// F_D90 = 0.5 + 2 r (l.h)^2, r = sqrt(a) (Burley, "Physically-Based Shading at Disney", SIGGRAPH
// 2012 course). The cosines are clamped to [0, 1]: for a back-facing n.v < 0 (interpolated normals)
// the raw (1 - n.v)^5 reaches 32 and drives the lobe negative.
glm::dvec3 diffuseBurley(const glm::dvec3& cMat, double nDotL, double nDotV, double lDotH,
                         double roughness, double metalness);

}  // namespace shadelab::reference
