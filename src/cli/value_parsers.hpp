#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "app/commands.hpp"

namespace shadelab {

// Parsers for option values. Each throws UsageError naming the option and what is wrong,
// e.g. "--size 0x5: width and height must be 1..16384".

// "X,Y,Z": three finite numbers.
glm::vec3 parseVec3(std::string_view option, std::string_view text);

// "R,G,B": three finite numbers, none negative (light and reflectance cannot be).
glm::vec3 parseColor(std::string_view option, std::string_view text);

// "WIDTHxHEIGHT", each 1..kMaxImageDimension.
ImageSize parseSize(std::string_view option, std::string_view text);

// "X,Y,Z:R,G,B": a point light's position and colour (colour components >= 0).
PointLight parseLight(std::string_view option, std::string_view text);

// A comma-separated list of finite numbers, each in [min, max].
std::vector<double> parseNumberList(std::string_view option, std::string_view text, double min,
                                    double max);

// A whole decimal number in [min, max].
long long parseInteger(std::string_view option, std::string_view text, long long min,
                       long long max);

// A finite number in [min, max].
double parseNumber(std::string_view option, std::string_view text, double min, double max);

}  // namespace shadelab
