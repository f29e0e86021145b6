// Output files are replaced whole or not at all: a failed write (a full disk, a file size
// limit) used to leave a truncated image, destroying any earlier one at that path.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#if !defined(_WIN32)
#include <sys/resource.h>
#endif

#include "io/image_files.hpp"
#include "io/replacing_file.hpp"
#include "user_error.hpp"
#include "util/errors.hpp"

namespace shadelab {
namespace {

std::filesystem::path freshFolder(const std::string& name) {
    const auto folder = std::filesystem::path(::testing::TempDir()) / "shadelab_output" / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

std::string contentOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> namesIn(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        names.push_back(entry.path().filename().string());
    }
    return names;
}

using testing_support::userErrorOf;

#if !defined(_WIN32)
// Lowers this process's file size limit for one scope; SIGXFSZ is ignored meanwhile, so a write
// past the limit fails with EFBIG instead of killing the test.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &saved_);
        previous_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit lowered = saved_;
        lowered.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &lowered);
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, previous_);
    }

  private:
    rlimit saved_{};
    void (*previous_)(int) = nullptr;
};
#endif

TEST(OutputFiles, CommitReplacesTheFileWhole) {
    const auto folder = freshFolder("commit");
    const auto path = folder / "image.png";
    std::ofstream(path) << "old";
    {
        ReplacingFile file(path);
        file.write("new ");
        EXPECT_EQ(contentOf(path), "old");  // untouched until commit
        file.write("content");
        file.commit();
    }
    EXPECT_EQ(contentOf(path), "new content");
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"image.png"});
}

TEST(OutputFiles, WithoutCommitNothingChanges) {
    const auto folder = freshFolder("abandon");
    const auto path = folder / "image.png";
    std::ofstream(path) << "old";
    {
        ReplacingFile file(path);
        file.write("half of it");
    }  // as when an exception leaves before commit()
    EXPECT_EQ(contentOf(path), "old");
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"image.png"});
    { ReplacingFile file(folder / "new.png"); }
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"image.png"});
}

TEST(OutputFiles, FailedWritesLeaveNoPartialImage) {
#if defined(_WIN32)
    GTEST_SKIP() << "needs a file size limit (setrlimit) to make writes fail";
#else
    const auto folder = freshFolder("full");
    const std::vector<float> linear(64 * 64 * 4, 0.5f);
    // Noise, so that even the compressed PNG is well over the limit.
    std::vector<std::uint8_t> noise(64 * 64 * 4);
    std::uint32_t state = 12345;
    for (auto& value : noise) {
        state = state * 1664525u + 1013904223u;
        value = static_cast<std::uint8_t>(state >> 24);
    }
    const std::vector<std::uint8_t> display(64 * 64 * 4, 128);
    const auto png = folder / "image.png";
    writePng(png, 64, 64, display);
    const std::string before = contentOf(png);
    std::string pngError;
    std::string pfmError;
    {
        const FileSizeLimit limit(1000);
        pfmError = userErrorOf([&] { writePfm(folder / "image.pfm", 64, 64, linear); });
        pngError = userErrorOf([&] { writePng(png, 64, 64, noise); });
    }
    EXPECT_EQ(pfmError, (folder / "image.pfm").string() + ": write failed: File too large");
    EXPECT_EQ(pngError, png.string() + ": write failed: File too large");
    EXPECT_EQ(contentOf(png), before);
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"image.png"});
#endif
}

TEST(OutputFiles, UnwritablePlacesAreOneLineErrors) {
    const auto folder = freshFolder("unwritable");
    EXPECT_EQ(
        userErrorOf([&] { ReplacingFile(folder / "missing" / "a.png"); }),
        (folder / "missing" / "a.png").string() + ": cannot be written: No such file or directory");
    std::filesystem::create_directory(folder / "dir.png");
    EXPECT_EQ(userErrorOf([&] {
                  ReplacingFile file(folder / "dir.png");
                  file.commit();
              }),
              (folder / "dir.png").string() + ": cannot be written: Is a directory");
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"dir.png"});
}

}  // namespace
}  // namespace shadelab
