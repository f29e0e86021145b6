#include "cli/value_parsers.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "util/errors.hpp"
#include "util/format.hpp"

namespace shadelab {

namespace {

[[noreturn]] void fail(std::string_view option, std::string_view text, const std::string& why) {
    throw UsageError(std::string(option) + " " + std::string(text) + ": " + why);
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = text.find(separator, start);
        parts.push_back(text.substr(start, end == std::string_view::npos ? end : end - start));
        if (end == std::string_view::npos) {
            return parts;
        }
        start = end + 1;
    }
}

bool toDouble(std::string_view text, double& value) {
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);  // from_chars rejects a leading '+'
    }
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end && std::isfinite(value);
}

glm::vec3 parseTriple(std::string_view option, std::string_view whole, std::string_view text,
                      const char* what) {
    const auto parts = split(text, ',');
    if (parts.size() != 3) {
        fail(option, whole, std::string("expected ") + what + " as three numbers X,Y,Z");
    }
    glm::vec3 out{};
    for (int i = 0; i < 3; ++i) {
        double value = 0;
        if (!toDouble(parts[i], value) || std::abs(value) > 1e30) {
            fail(option, whole,
                 std::string("'").append(parts[i]).append("' is not a finite number"));
        }
        out[i] = float(value);
    }
    return out;
}

}  // namespace

glm::vec3 parseVec3(std::string_view option, std::string_view text) {
    return parseTriple(option, text, text, "a vector");
}

glm::vec3 parseColor(std::string_view option, std::string_view text) {
    const glm::vec3 color = parseTriple(option, text, text, "a colour");
    if (color.r < 0 || color.g < 0 || color.b < 0) {
        fail(option, text, "colour components must not be negative");
    }
    return color;
}

ImageSize parseSize(std::string_view option, std::string_view text) {
    const auto parts = split(text, 'x');
    if (parts.size() != 2) {
        fail(option, text, "expected WIDTHxHEIGHT, e.g. 1280x720");
    }
    ImageSize size;
    std::uint32_t* targets[2] = {&size.width, &size.height};
    for (int i = 0; i < 2; ++i) {
        const char* end = parts[i].data() + parts[i].size();
        unsigned long long value = 0;
        const auto [ptr, ec] = std::from_chars(parts[i].data(), end, value);
        if (ec != std::errc() || ptr != end || parts[i].empty()) {
            fail(option, text, "expected WIDTHxHEIGHT, e.g. 1280x720");
        }
        if (value < 1 || value > kMaxImageDimension) {
            fail(option, text, "width and height must be 1.." + std::to_string(kMaxImageDimension));
        }
        *targets[i] = std::uint32_t(value);
    }
    return size;
}

PointLight parseLight(std::string_view option, std::string_view text) {
    const auto parts = split(text, ':');
    if (parts.size() != 2) {
        fail(option, text, "expected X,Y,Z:R,G,B (position and colour)");
    }
    PointLight light;
    light.position = parseTriple(option, text, parts[0], "a position");
    light.color = parseTriple(option, text, parts[1], "a colour");
    if (light.color.r < 0 || light.color.g < 0 || light.color.b < 0) {
        fail(option, text, "colour components must not be negative");
    }
    return light;
}

double parseNumber(std::string_view option, std::string_view text, double min, double max) {
    double value = 0;
    if (!toDouble(text, value)) {
        fail(option, text, "not a finite number");
    }
    if (value < min || value > max) {
        fail(option, text,
             "must be between " + formatNumber(min, 6) + " and " + formatNumber(max, 6));
    }
    return value;
}

}  // namespace shadelab

namespace shadelab {

long long parseInteger(std::string_view option, std::string_view text, long long min,
                       long long max) {
    long long value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end) {
        fail(option, text, "not a whole number");
    }
    if (value < min || value > max) {
        fail(option, text,
             "must be between " + std::to_string(min) + " and " + std::to_string(max));
    }
    return value;
}

std::vector<double> parseNumberList(std::string_view option, std::string_view text, double min,
                                    double max) {
    std::vector<double> values;
    for (const std::string_view part : split(text, ',')) {
        values.push_back(parseNumber(option, part, min, max));
    }
    return values;
}

}  // namespace shadelab
