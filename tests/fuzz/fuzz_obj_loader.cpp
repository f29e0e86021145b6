// libFuzzer target for the OBJ/MTL loading path: loadObjFromText with the input split into OBJ
// and MTL text (see obj_fuzz_case.hpp). A UserError is the expected answer to bad input; a
// broken contract aborts, and anything else thrown terminates, so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "obj_fuzz_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const shadelab::fuzz::ObjFuzzResult result = shadelab::fuzz::runObjFuzzCase(input);
    if (!result.violation.empty()) {
        std::fprintf(stderr, "loader contract broken: %s\n", result.violation.c_str());
        std::abort();
    }
    return 0;
}
