#pragma once

#include <istream>
#include <streambuf>
#include <string_view>

namespace shadelab {

// An istream over text that is already in memory. std::istringstream would copy it, doubling the
// peak memory for large models.
class MemoryStream : private std::streambuf, public std::istream {
  public:
    explicit MemoryStream(std::string_view text)
        : std::istream(static_cast<std::streambuf*>(this)) {
        // The get area is only read from; std::streambuf needs non-const pointers regardless.
        char* begin = const_cast<char*>(text.data());
        setg(begin, begin, begin + text.size());
    }
};

}  // namespace shadelab
