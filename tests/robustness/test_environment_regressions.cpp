// Inputs fuzz_environment once broke the environment-map reader with, and the fixes they led to.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "io/environment_file.hpp"
#include "util/errors.hpp"

namespace shadelab {
namespace {

std::vector<unsigned char> corpusBytes(const char* name) {
    std::ifstream in(std::filesystem::path(SHADELAB_FUZZ_CORPUS_DIR) / "environment" / name,
                     std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string errorOf(const std::vector<unsigned char>& bytes, EnvironmentFileFormat format,
                    const std::string& label) {
    try {
        decodeEnvironmentFile(bytes, format, label);
    } catch (const UserError& error) {
        return error.what();
    }
    return "";
}

// A run-length encoded .hdr cut short: stb_image read zeros past the end, and a zero run
// length advances nothing, so the decoder spun for ever.
TEST(EnvironmentRegressions, TruncatedRunLengthHdrEndsWithAnError) {
    const auto bytes = corpusBytes("truncated_rle_ends_in_zero_runs.hdr");
    ASSERT_FALSE(bytes.empty());
    EXPECT_NE(errorOf(bytes, EnvironmentFileFormat::Hdr, "map.hdr"), "");
}

// A truncated .exr: tinyexr's LoadEXRFromMemory leaked the header and the decoded planes
// (LeakSanitizer in the fuzz build); the reader now owns both on every path.
TEST(EnvironmentRegressions, TruncatedExrIsRefused) {
    const auto bytes = corpusBytes("truncated.exr");
    ASSERT_FALSE(bytes.empty());
    EXPECT_EQ(errorOf(bytes, EnvironmentFileFormat::Exr, "map.exr").rfind("map.exr: ", 0), 0u);
}

// A header declaring more texels than the file's bytes can encode is refused before the
// texels are allocated.
TEST(EnvironmentRegressions, DeclaredSizeMustFitTheFile) {
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8000 +X 16000\n";
    std::vector<unsigned char> bytes(header.begin(), header.end());
    bytes.resize(bytes.size() + 64, 0x80);
    EXPECT_EQ(errorOf(bytes, EnvironmentFileFormat::Hdr, "big.hdr"),
              "big.hdr: declared size 16000x8000 is more than a file of " +
                  std::to_string(bytes.size()) + " bytes can hold");
}

}  // namespace
}  // namespace shadelab
