// libFuzzer target for the glTF loading path: loadGltfBytes (tinygltf's JSON and GLB parsing,
// accessor reading with its range checks, node flattening, material mapping, tangent
// generation) and the decoding of the images it finds. See gltf_fuzz_case.hpp.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "gltf_fuzz_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const shadelab::fuzz::GltfFuzzResult result = shadelab::fuzz::runGltfFuzzCase(input);
    if (!result.violation.empty()) {
        std::fprintf(stderr, "glTF loader contract broken: %s\n", result.violation.c_str());
        std::abort();
    }
    return 0;
}
