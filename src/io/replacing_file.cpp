#include "io/replacing_file.hpp"

#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>

#include "io/file_descriptor.hpp"
#include "util/errors.hpp"

namespace shadelab {

ReplacingFile::ReplacingFile(const std::filesystem::path& path) : path_(path) {
    static std::atomic<unsigned> counter{0};
    // Hidden, in the same folder (rename only replaces atomically within one file system), and
    // unique per process and call; creating it exclusively never reuses a file already there.
    // The name is shortened so that a name near the length limit still gets a temporary.
    std::string prefix = ".";
    prefix += path.filename().string().substr(0, 200);
    prefix += ".tmp-" + std::to_string(currentProcessId()) + "-";
    for (int attempt = 0; attempt < 100; ++attempt) {
        temporary_ = path.parent_path() / (prefix + std::to_string(counter++));
        file_ = FileDescriptor::createNew(temporary_);
        if (file_.valid() || errno != EEXIST) {
            break;
        }
    }
    if (!file_.valid()) {
        throw UserError(path_.string() + ": cannot be written: " + errnoMessage(errno));
    }
}

ReplacingFile::~ReplacingFile() {
    if (!committed_) {
        file_.close();
        std::error_code ignored;
        std::filesystem::remove(temporary_, ignored);
    }
}

void ReplacingFile::write(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const char*>(data);
    while (size > 0) {
        const long long written = file_.write(bytes, size);
        if (written < 0) {
            throw UserError(path_.string() + ": write failed: " + errnoMessage(errno));
        }
        bytes += written;
        size -= static_cast<std::size_t>(written);
    }
}

void ReplacingFile::commit() {
    // close() is where some file systems (NFS) report a failed write.
    if (!file_.close()) {
        throw UserError(path_.string() + ": write failed: " + errnoMessage(errno));
    }
    // std::filesystem::rename replaces an existing file on POSIX and on Windows alike.
    std::error_code error;
    std::filesystem::rename(temporary_, path_, error);
    if (error) {
        throw UserError(path_.string() + ": cannot be written: " + error.message());
    }
    committed_ = true;
}

}  // namespace shadelab
