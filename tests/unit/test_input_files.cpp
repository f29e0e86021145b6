// Inputs that are not regular files (a named pipe, a folder, a device, a socket) are refused with
// one line, at once, before anything is read: as the model, as its MTL file, as an image.
// POSIX only: Windows has no FIFOs or UNIX sockets in its file system, nor /dev/zero.
#if !defined(_WIN32)
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include "io/image_files.hpp"
#include "io/input_file.hpp"
#include "obj_test_support.hpp"
#include "scene/obj/obj_loader.hpp"
#include "scene/scene_loader.hpp"

namespace shadelab {
namespace {

using testing_support::allWarnings;
using testing_support::kQuadVertices;
using testing_support::writeFile;

enum class Kind { fifo, directory, characterDevice, socket };

struct KindCase {
    Kind kind;
    const char* name;
    const char* says;  // what the error calls it
};

const KindCase kCases[] = {
    {Kind::fifo, "Fifo", "is a named pipe (FIFO), not a regular file"},
    {Kind::directory, "Directory", "is a directory"},
    {Kind::characterDevice, "DevZero", "is a character device, not a regular file"},
    {Kind::socket, "Socket", "is a socket, not a regular file"},
};

// A short folder of its own: a UNIX socket's path must fit in 108 bytes, which the test temp
// folder with the test names in it does not promise.
class ShortFolder {
  public:
    ShortFolder() {
        char name[] = "/tmp/shadelab-input-XXXXXX";
        if (::mkdtemp(name) == nullptr) {
            ADD_FAILURE() << "mkdtemp failed";
        }
        path_ = name;
    }
    ~ShortFolder() {
        for (const int fd : sockets_) {
            ::close(fd);
        }
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ShortFolder(const ShortFolder&) = delete;
    ShortFolder& operator=(const ShortFolder&) = delete;
    const std::filesystem::path& path() const { return path_; }

    // Makes `name` in this folder a thing of `kind`; returns its path.
    std::filesystem::path make(Kind kind, const std::string& name) {
        const std::filesystem::path target = path_ / name;
        switch (kind) {
            case Kind::fifo:
                EXPECT_EQ(::mkfifo(target.c_str(), 0600), 0);
                break;
            case Kind::directory:
                std::filesystem::create_directory(target);
                break;
            case Kind::characterDevice:
                std::filesystem::create_symlink("/dev/zero", target);
                break;
            case Kind::socket: {
                const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
                EXPECT_GE(fd, 0);
                sockaddr_un address{};
                address.sun_family = AF_UNIX;
                std::snprintf(address.sun_path, sizeof(address.sun_path), "%s", target.c_str());
                EXPECT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)),
                          0);
                EXPECT_EQ(::listen(fd, 1), 0);  // a listening socket, as a real server's would be
                sockets_.push_back(fd);
                break;
            }
        }
        return target;
    }

  private:
    std::filesystem::path path_;
    std::vector<int> sockets_;
};

// Runs `action` on its own thread and returns the UserError it throws. A regression that blocks
// (opening a FIFO waits for a writer) or reads forever (/dev/zero) must fail the test, not hang
// the suite: after 5 s the FIFO, if any, is opened for writing and closed, which releases a
// blocked open(); whatever still runs after that ends the test program with a failure.
template <typename Action>
std::string errorWithin(const Action& action, const std::filesystem::path& fifo = {}) {
    std::packaged_task<std::string()> task([&] {
        try {
            action();
        } catch (const UserError& error) {
            return std::string(error.what());
        }
        return std::string("(no error)");
    });
    std::future<std::string> result = task.get_future();
    std::thread worker(std::move(task));
    if (result.wait_for(std::chrono::seconds(5)) == std::future_status::ready) {
        worker.join();
        return result.get();
    }
    ADD_FAILURE() << "still waiting after 5 s: the input was not refused at once";
    if (!fifo.empty()) {
        const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
        if (writer >= 0) {
            ::close(writer);
        }
    }
    if (result.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
        std::fprintf(stderr, "input-file test hung; ending the test program\n");
        std::_Exit(1);
    }
    worker.join();
    return result.get();
}

class InputFiles : public ::testing::TestWithParam<KindCase> {};

TEST_P(InputFiles, RefusedAsTheModel) {
    ShortFolder folder;
    const std::filesystem::path model = folder.make(GetParam().kind, "model.obj");
    const std::string expected = model.string() + ": " + GetParam().says;
    const auto fifo = GetParam().kind == Kind::fifo ? model : std::filesystem::path();
    EXPECT_EQ(errorWithin([&] { loadObjFile(model); }, fifo), expected);
    // The viewer's and the render command's way in: the mesh cache hashes the file first.
    EXPECT_EQ(errorWithin(
                  [&] {
                      loadScene(model.string(), {false, std::nullopt});
                  },
                  fifo),
              expected);
    EXPECT_EQ(errorWithin(
                  [&] {
                      loadScene(model.string(), {true, folder.path() / "cache"});
                  },
                  fifo),
              expected);
}

TEST_P(InputFiles, RefusedAsTheMaterialLibraryWithOneWarning) {
    ShortFolder folder;
    const std::filesystem::path library = folder.make(GetParam().kind, "m.mtl");
    const std::filesystem::path model = folder.path() / "model.obj";
    writeFile(model, "mtllib m.mtl\n" + std::string(kQuadVertices) + "usemtl red\nf 1 2 3 4\n");
    const auto fifo = GetParam().kind == Kind::fifo ? library : std::filesystem::path();
    Scene scene;
    EXPECT_EQ(errorWithin(
                  [&] {
                      scene = loadScene(model.string(), {false, std::nullopt});
                  },
                  fifo),
              "(no error)");
    const std::string expected = model.string() + ":1: material library not loaded (" +
                                 library.string() + ": " + GetParam().says + ")";
    ASSERT_FALSE(scene.warnings.empty());
    EXPECT_EQ(scene.warnings[0], expected) << allWarnings(scene);
    EXPECT_EQ(scene.warnings[0].find('\n'), std::string::npos);
}

TEST_P(InputFiles, RefusedAsAnImage) {
    ShortFolder folder;
    const std::filesystem::path image = folder.make(GetParam().kind, "sky.pfm");
    const auto fifo = GetParam().kind == Kind::fifo ? image : std::filesystem::path();
    EXPECT_EQ(errorWithin([&] { readPfm(image); }, fifo), image.string() + ": " + GetParam().says);
}

INSTANTIATE_TEST_SUITE_P(EveryKind, InputFiles, ::testing::ValuesIn(kCases),
                         [](const auto& testCase) { return std::string(testCase.param.name); });

TEST(InputFiles, RegularFilesAreReadWhole) {
    ShortFolder folder;
    writeFile(folder.path() / "a.txt", "hello\n");
    EXPECT_EQ(readInputFile(folder.path() / "a.txt", "a.txt"), "hello\n");
    EXPECT_EQ(readInputFile(folder.path() / "a.txt", "a.txt").size(), 6u);
    const InputFile file = openInputFile(folder.path() / "a.txt", "a.txt");
    EXPECT_EQ(file.size, 6u);
    // Blocking reads again: O_NONBLOCK was only for the open.
    EXPECT_EQ(::fcntl(file.descriptor.get(), F_GETFL) & O_NONBLOCK, 0);
}

TEST(InputFiles, MissingFileIsNamed) {
    ShortFolder folder;
    EXPECT_EQ(errorWithin([&] { openInputFile(folder.path() / "none.obj", "none.obj"); }),
              "none.obj: no such file");
}

}  // namespace
}  // namespace shadelab
#endif  // !defined(_WIN32)
