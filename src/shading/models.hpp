#pragma once

#include <glm/glm.hpp>

#include "shading/registry.hpp"
#include "shading/types.hpp"

// The full shading models: outgoing radiance L_o at a surface point, and the debug-view
// quantities the viewer can show instead of it.
namespace shadelab::reference {

// L_o = c_emit + c_ambient (x) c_diff + sum over lights of f_r (x) c_light (n.l)+.
// v and l are taken towards the camera and each light, falling back to n when degenerate as
// the shaders do; `point.normal` must be unit length.
glm::dvec3 shade(ShadingModel model, const MaterialParams& material, const PbrTerms& terms,
                 const ShadingPoint& point, const SceneLighting& lighting);

// Debug-view quantities, for light 0 only. Scalars fill all three channels.
enum class Term {
    Ambient,   // c_ambient (x) c_diff, times the occlusion factor
    Emissive,  // c_emit
    Diffuse,   // diffuse lobe (x) c_light (n.l)+ of light 0
    Specular,  // specular lobe (x) c_light (n.l)+ of light 0
    NDotL,     // (n.l)+
    NDotH,     // (n.h)+
    NDotV,     // (n.v)+
    HDotV,     // h.v, unclamped
    D,         // selected NDF (PBR models only)
    F,         // Schlick Fresnel, rgb (PBR models only)
    G,         // selected masking-shadowing (PBR models only)
    F0,        // base reflectivity, rgb (PBR models only)
};

// For one light, shade() == Emissive + Ambient + Diffuse + Specular, summed in that order,
// bit for bit. Quantities of light 0 are 0 when there is no light. Throws
// std::invalid_argument for D, F, G and F0 with BlinnPhong, which has no such terms.
glm::dvec3 term(ShadingModel model, Term which, const MaterialParams& material,
                const PbrTerms& terms, const ShadingPoint& point, const SceneLighting& lighting);

}  // namespace shadelab::reference
