#include <cstdio>

#include "app/commands.hpp"
#include "io/replacing_file.hpp"
#include "scene/materialtest.hpp"
#include "util/errors.hpp"

namespace shadelab {

namespace {

void writeText(const std::filesystem::path& path, const std::string& text) {
    ReplacingFile out(path);
    out.write(text);
    out.commit();
    std::printf("%s\n", path.string().c_str());
}

}  // namespace

int runGenerateMaterialTest(const std::filesystem::path& directory) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error) {
        throw UserError(directory.string() + ": cannot create folder: " + error.message());
    }
    const GeneratedModel model = generateMaterialTest();
    writeText(directory / (std::string(kMaterialTestName) + ".obj"), model.obj);
    writeText(directory / (std::string(kMaterialTestName) + ".mtl"), model.mtl);
    return 0;
}

}  // namespace shadelab
