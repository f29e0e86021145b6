// libFuzzer target for the mesh-cache reader: the input is the bytes of a cache entry, loaded
// as the entry of a small fixed model (see mesh_cache_fuzz_case.hpp). A broken contract
// aborts, and anything thrown terminates, so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include <unistd.h>

#include "mesh_cache_fuzz_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path folder =
        std::filesystem::temp_directory_path() /
        ("shadelab-fuzz-cache-" + std::to_string(::getpid()));
    const std::string_view entry(reinterpret_cast<const char*>(data), size);
    const shadelab::fuzz::MeshCacheFuzzResult result =
        shadelab::fuzz::runMeshCacheFuzzCase(entry, folder);
    if (!result.violation.empty()) {
        std::fprintf(stderr, "mesh cache contract broken: %s\n", result.violation.c_str());
        std::abort();
    }
    return 0;
}
