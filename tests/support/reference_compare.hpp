#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gpu_fixture.hpp"
#include "render/headless.hpp"
#include "shading/conversions.hpp"
#include "shading/models.hpp"

namespace shadelab::testing {

// How far GPU output is from the reference over all covered pixels.
struct Comparison {
    int pixels = 0;              // pixels compared
    double worstAbsolute = 0.0;  // max |gpu - reference| over channels
    double worstRelative = 0.0;  // max |gpu - reference| / max(|reference|, floor)
    int failures = 0;            // channels outside the tolerance
    std::string firstFailure;    // a description of the first one
};

// Per-channel tolerance: |gpu - reference| <= absolute + relative * |reference|.
struct Tolerance {
    double absolute = 0.0;
    double relative = 0.0;
};

// Renders the position and normal views and `view` with `config`, then evaluates
// `expected(point)` on exactly the GPU's per-pixel position and normal and compares.
Comparison compareWithReference(
    HeadlessRenderer& renderer, FrameInput input, View view,
    const std::function<glm::dvec3(const reference::ShadingPoint&)>& expected, Tolerance tolerance);

std::string describe(const Comparison& comparison);

}  // namespace shadelab::testing
