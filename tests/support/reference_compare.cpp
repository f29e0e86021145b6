#include "reference_compare.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "shared/gpu_types.h"

namespace shadelab::testing {

Comparison compareWithReference(
    HeadlessRenderer& renderer, FrameInput input, View view,
    const std::function<glm::dvec3(const reference::ShadingPoint&)>& expected,
    Tolerance tolerance) {
    input.shading.view = View::Position;
    const FrameImages positions = renderer.render(input);
    input.shading.view = View::Normal;
    const FrameImages normals = renderer.render(input);
    input.shading.view = view;
    const FrameImages shaded = renderer.render(input);

    Comparison result;
    // Relative errors are measured against at least this much, so that values that
    // should be 0 are judged by the absolute tolerance.
    constexpr double kRelativeFloor = 1e-3;
    for (std::uint32_t y = 0; y < shaded.height; ++y) {
        for (std::uint32_t x = 0; x < shaded.width; ++x) {
            if (!covered(positions, x, y)) {
                continue;
            }
            reference::ShadingPoint point;
            point.position = glm::dvec3(glm::vec3(linearAt(positions, x, y)));
            point.normal = glm::dvec3(glm::vec3(linearAt(normals, x, y)));
            const glm::dvec3 want = expected(point);
            const glm::dvec3 got = glm::dvec3(glm::vec3(linearAt(shaded, x, y)));
            ++result.pixels;
            for (int c = 0; c < 3; ++c) {
                const double error = std::abs(got[c] - want[c]);
                if (!std::isfinite(got[c])) {
                    ++result.failures;
                    continue;
                }
                result.worstAbsolute = std::max(result.worstAbsolute, error);
                result.worstRelative = std::max(
                    result.worstRelative, error / std::max(std::abs(want[c]), kRelativeFloor));
                if (error > tolerance.absolute + tolerance.relative * std::abs(want[c])) {
                    if (result.failures++ == 0) {
                        std::ostringstream text;
                        text << "pixel " << x << "," << y << " channel " << c << ": gpu " << got[c]
                             << " reference " << want[c] << " (position " << point.position.x << ","
                             << point.position.y << "," << point.position.z << ")";
                        result.firstFailure = text.str();
                    }
                }
            }
        }
    }
    return result;
}

std::string describe(const Comparison& comparison) {
    std::ostringstream text;
    text << comparison.pixels << " pixels, worst absolute error " << comparison.worstAbsolute
         << ", worst relative error " << comparison.worstRelative << ", " << comparison.failures
         << " channels out of tolerance";
    if (!comparison.firstFailure.empty()) {
        text << "; first: " << comparison.firstFailure;
    }
    return text.str();
}

}  // namespace shadelab::testing
