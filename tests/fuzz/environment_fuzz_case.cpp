#include "environment_fuzz_case.hpp"

#include <cmath>
#include <cstdint>
#include <exception>
#include <span>

#include "io/environment_file.hpp"
#include "util/errors.hpp"

namespace shadelab::fuzz {

namespace {

constexpr std::string_view kExrMagic("\x76\x2f\x31\x01", 4);

std::string imageViolation(const FloatImage& image) {
    if (image.width == 0 || image.height == 0 || image.width > kMaxEnvironmentWidth ||
        image.height > kMaxEnvironmentHeight) {
        return "decoded size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
               " outside the limits";
    }
    if (image.rgb.size() != std::size_t(image.width) * image.height * 3) {
        return "texel count does not match the size";
    }
    for (const float value : image.rgb) {
        if (!std::isfinite(value) || value < 0.0f) {
            return "a negative or non-finite texel passed the checks";
        }
    }
    return "";
}

}  // namespace

EnvironmentFuzzResult runEnvironmentFuzzCase(std::string_view data) {
    const bool exr = data.starts_with(kExrMagic);
    const std::string label = exr ? "fuzz.exr" : "fuzz.hdr";
    const std::span bytes(reinterpret_cast<const unsigned char*>(data.data()), data.size());
    EnvironmentFuzzResult result;
    try {
        const FloatImage image = decodeEnvironmentFile(
            bytes, exr ? EnvironmentFileFormat::Exr : EnvironmentFileFormat::Hdr, label);
        result.loaded = true;
        result.violation = imageViolation(image);
    } catch (const UserError& error) {
        result.error = error.what();
        if (!result.error.starts_with(label + ": ") || result.error.size() <= label.size() + 2) {
            result.violation = "error does not name the file and a problem: " + result.error;
        } else if (result.error.find_first_of("\n\r") != std::string::npos) {
            result.violation = "error is not one line: " + result.error;
        }
    }
    return result;
}

}  // namespace shadelab::fuzz
