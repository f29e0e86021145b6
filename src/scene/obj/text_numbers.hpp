#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace shadelab {

enum class NumberStatus {
    ok,
    notANumber,  // text, hex, nan, inf, "1.#IND", trailing junk...
    tooLarge,    // a decimal number whose magnitude exceeds FLT_MAX
    tooLong,     // more digits or a larger exponent than tinyobjloader reads correctly
};

// Checks that `token` is a whole decimal number that a float can hold, and that tinyobjloader
// reads as that number. An optional leading '+' is accepted (tinyobjloader reads it); values
// too small for a float simply become zero.
NumberStatus checkFloatToken(std::string_view token, double* value = nullptr);

// Checks that `token` is a whole decimal integer that fits in an int.
bool parseIntToken(std::string_view token, int* value);

// An OBJ element index: optional '-', then digits. `magnitude` saturates instead of wrapping so
// that absurd values are still reported as out of range rather than turning into small numbers.
struct IndexToken {
    bool valid = false;
    bool negative = false;
    std::uint64_t magnitude = 0;
};
IndexToken parseIndexToken(std::string_view token);

// `token` in single quotes for messages, shortened if very long.
std::string quoteToken(std::string_view token);

// The message for a token that failed checkFloatToken, e.g. "'1.#IND' is not a number".
std::string describeBadNumber(std::string_view token, NumberStatus status);

}  // namespace shadelab
