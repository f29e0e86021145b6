#pragma once

#include <string>

namespace shadelab {

// Formats a number with at most `decimals` decimals and no trailing zeros ("0.25", "-3"),
// independent of the C locale, so generated files are reproducible byte for byte.
std::string formatNumber(double value, int decimals);

}  // namespace shadelab
