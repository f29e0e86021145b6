#pragma once

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "scene/scene.hpp"
#include "user_error.hpp"
#include "util/errors.hpp"

namespace shadelab::testing_support {

// A fresh, empty folder under the test temp dir, unique per call.
inline std::filesystem::path makeTempFolder(const std::string& name) {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "shadelab_obj" /
                                   (std::string(info->test_suite_name()) + "_" + info->name() +
                                    "_" + name + "_" + std::to_string(counter++));
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

inline void writeFile(const std::filesystem::path& path, std::string_view content) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    ASSERT_TRUE(out.good()) << path;
}

inline int countWarningsContaining(const Scene& scene, std::string_view needle) {
    int count = 0;
    for (const auto& warning : scene.warnings) {
        count += warning.find(needle) != std::string::npos ? 1 : 0;
    }
    return count;
}

inline std::string allWarnings(const Scene& scene) {
    std::string joined;
    for (const auto& warning : scene.warnings) {
        joined += warning + "\n";
    }
    return joined;
}

// A unit quad in the xy plane (two triangles after loading), for tests about something else.
inline constexpr std::string_view kQuadVertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

}  // namespace shadelab::testing_support
