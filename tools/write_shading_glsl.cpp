// Writes the GLSL the shading registry generates (src/shading/registry.cpp) into a shaders/
// folder: shaders/generated/shading_vocabulary.glsl and shaders/generated/pbr_terms.glsl.
// The files are kept in the repository, so that the shaders compile from the sources alone
// (glslc, premake, a run-time compiler); the unit test Registry.GeneratedGlslIsCurrent fails
// while they differ from the registry.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "shading/registry.hpp"

namespace {

bool writeFile(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
        std::fprintf(stderr, "write_shading_glsl: cannot write %s\n", path.string().c_str());
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: write_shading_glsl SHADERS_DIR\n");
        return 2;
    }
    const std::filesystem::path folder = std::filesystem::path(argv[1]) / "generated";
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    const bool ok = writeFile(folder / "shading_vocabulary.glsl", shadelab::vocabularyGlsl()) &&
                    writeFile(folder / "pbr_terms.glsl", shadelab::pbrTermsGlsl());
    return ok ? 0 : 1;
}
