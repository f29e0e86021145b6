// libFuzzer target for the environment-map reader: decodeEnvironmentFile, that is the size
// limits checked before allocating, then stb_image's Radiance .hdr decoder (compiled into this
// fuzzer with its instrumentation) or tinyexr, and the texel checks.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "environment_fuzz_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const shadelab::fuzz::EnvironmentFuzzResult result = shadelab::fuzz::runEnvironmentFuzzCase(
        std::string_view(reinterpret_cast<const char*>(data), size));
    if (!result.violation.empty()) {
        std::fprintf(stderr, "environment reader contract broken: %s\n", result.violation.c_str());
        std::abort();
    }
    return 0;
}
