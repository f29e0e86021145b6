#pragma once

#include "render/shading_config.hpp"
#include "scene/scene.hpp"
#include "shading/types.hpp"

// The renderer's vocabulary (float materials, model and term choices) in the reference's
// double-precision terms, for the GPU-vs-reference tests and the albedo tables.
namespace shadelab::reference {

MaterialParams toReference(const Material& material);
// The terms `model` really evaluates (the spec's for pbr, the choice for pbr-custom).
PbrTerms toReference(shadelab::ShadingModel model, const shadelab::PbrTerms& chosen);
ShadingModel toReference(shadelab::ShadingModel model);

}  // namespace shadelab::reference
