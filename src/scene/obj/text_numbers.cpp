#include "scene/obj/text_numbers.hpp"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace shadelab {
namespace {

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// from_chars reports both overflow and underflow as result_out_of_range without giving a value.
// Which one it was follows from the decimal exponent of the first significant digit: positive
// means the number is huge, negative means it is tiny. `token` is known to be a complete decimal
// number at this point.
bool outOfRangeMeansHuge(std::string_view token) {
    std::size_t i = 0;
    if (i < token.size() && (token[i] == '-' || token[i] == '+')) {
        ++i;
    }
    std::int64_t leadExponent = 0;
    bool seenSignificant = false;
    std::int64_t zerosAfterPoint = 0;
    bool afterPoint = false;
    for (; i < token.size() && token[i] != 'e' && token[i] != 'E'; ++i) {
        const char c = token[i];
        if (c == '.') {
            afterPoint = true;
        } else if (!seenSignificant && c == '0') {
            zerosAfterPoint += afterPoint ? 1 : 0;
        } else if (!seenSignificant) {
            seenSignificant = true;
            leadExponent = afterPoint ? -(zerosAfterPoint + 1) : 0;
        } else if (!afterPoint) {
            ++leadExponent;
        }
    }
    std::int64_t exponent = 0;
    bool negativeExponent = false;
    if (i < token.size()) {
        ++i;  // 'e' or 'E'
        if (i < token.size() && (token[i] == '-' || token[i] == '+')) {
            negativeExponent = token[i] == '-';
            ++i;
        }
        for (; i < token.size(); ++i) {
            exponent = std::min<std::int64_t>(exponent * 10 + (token[i] - '0'), 1'000'000'000);
        }
    }
    return leadExponent + (negativeExponent ? -exponent : exponent) > 0;
}

// tinyobjloader computes mantissa * 5^e * 2^e in double. With more than about 308 digits before
// the point the mantissa is infinite, and from an exponent of 442 on 5^e is: a number as
// harmless as 0e500 then reads as 0 * inf = NaN, 1<320 zeros>e-300 as inf. No file writes
// numbers like these; they are refused rather than handed over as NaN or inf.
constexpr std::size_t kMaxDigits = 300;
constexpr std::int64_t kMaxExponent = 400;

bool tinyobjReadsCorrectly(std::string_view token) {
    std::size_t i = 0;
    std::size_t digits = 0;
    for (; i < token.size() && token[i] != 'e' && token[i] != 'E'; ++i) {
        digits += isDigit(token[i]) ? 1 : 0;
    }
    if (digits > kMaxDigits) {
        return false;
    }
    if (i == token.size() || ++i == token.size() || token[i] == '-') {
        return true;  // no exponent, or a negative one: 5^e only shrinks towards 0
    }
    if (token[i] == '+') {
        ++i;
    }
    std::int64_t exponent = 0;
    for (; i < token.size(); ++i) {
        exponent = std::min<std::int64_t>(exponent * 10 + (token[i] - '0'), kMaxExponent + 1);
    }
    return exponent <= kMaxExponent;
}

}  // namespace

NumberStatus checkFloatToken(std::string_view token, double* value) {
    std::string_view digits = token;
    // from_chars rejects a leading '+', tinyobjloader accepts it; "+-1" must still fail.
    if (!digits.empty() && digits.front() == '+') {
        digits.remove_prefix(1);
        if (digits.empty() || !(isDigit(digits.front()) || digits.front() == '.')) {
            return NumberStatus::notANumber;
        }
    }
    double parsed = 0.0;
    const char* end = digits.data() + digits.size();
    const auto [ptr, ec] = std::from_chars(digits.data(), end, parsed, std::chars_format::general);
    if (ptr != end || digits.empty()) {
        return NumberStatus::notANumber;
    }
    if (ec == std::errc::result_out_of_range) {
        if (outOfRangeMeansHuge(digits)) {
            return NumberStatus::tooLarge;
        }
        parsed = 0.0;
    } else if (ec != std::errc{}) {
        return NumberStatus::notANumber;
    }
    // from_chars also spells out "inf", "infinity" and "nan": not numbers in a model file.
    if (!std::isfinite(parsed)) {
        return NumberStatus::notANumber;
    }
    if (std::fabs(parsed) > static_cast<double>(FLT_MAX)) {
        return NumberStatus::tooLarge;
    }
    if (!tinyobjReadsCorrectly(digits)) {
        return NumberStatus::tooLong;
    }
    if (value != nullptr) {
        *value = parsed;
    }
    return NumberStatus::ok;
}

bool parseIntToken(std::string_view token, int* value) {
    int parsed = 0;
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, parsed);
    if (token.empty() || ptr != end || ec != std::errc{}) {
        return false;
    }
    if (value != nullptr) {
        *value = parsed;
    }
    return true;
}

IndexToken parseIndexToken(std::string_view token) {
    IndexToken result;
    std::size_t i = 0;
    if (i < token.size() && token[i] == '-') {
        result.negative = true;
        ++i;
    }
    if (i == token.size()) {
        return result;
    }
    constexpr std::uint64_t kSaturated = std::uint64_t{1} << 62;
    for (; i < token.size(); ++i) {
        if (!isDigit(token[i])) {
            return result;
        }
        result.magnitude =
            std::min(kSaturated, result.magnitude * 10 + static_cast<unsigned>(token[i] - '0'));
    }
    result.valid = true;
    return result;
}

std::string quoteToken(std::string_view token) {
    constexpr std::size_t kMaxShown = 40;
    std::string quoted(1, '\'');
    quoted += token.substr(0, kMaxShown);
    quoted += token.size() > kMaxShown ? "...'" : "'";
    return quoted;
}

std::string describeBadNumber(std::string_view token, NumberStatus status) {
    if (status == NumberStatus::tooLarge) {
        return std::string(token.substr(0, 40)) + (token.size() > 40 ? "..." : "") +
               " does not fit in a float";
    }
    if (status == NumberStatus::tooLong) {
        return quoteToken(token) + " has more than 300 digits or an exponent above 400";
    }
    if (!token.empty() && token.front() == '#') {
        return quoteToken(token) + " is not a number (comments must be on a line of their own)";
    }
    return quoteToken(token) + " is not a number";
}

}  // namespace shadelab
