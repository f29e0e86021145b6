#pragma once

#include <string>
#include <string_view>

namespace shadelab::fuzz {

struct EnvironmentFuzzResult {
    bool loaded = false;
    std::string error;
    std::string violation;  // empty when the reader kept its contract
};

// Decodes one input with decodeEnvironmentFile, as OpenEXR when it starts with OpenEXR's magic
// number and as Radiance .hdr otherwise (so both decoders see every mutation of their own
// format), and checks the contract: a one-line UserError naming the file, or an image within
// the size limits with exactly width * height * 3 finite, non-negative floats.
EnvironmentFuzzResult runEnvironmentFuzzCase(std::string_view data);

}  // namespace shadelab::fuzz
