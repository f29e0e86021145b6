// libFuzzer target for texture image decoding: decodeImage (the size limits checked before
// allocating, then stb_image, compiled into this fuzzer with its instrumentation).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "gltf_fuzz_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string violation = shadelab::fuzz::runImageFuzzCase(
        std::string_view(reinterpret_cast<const char*>(data), size));
    if (!violation.empty()) {
        std::fprintf(stderr, "image decoder contract broken: %s\n", violation.c_str());
        std::abort();
    }
    return 0;
}
