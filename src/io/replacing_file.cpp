#include "io/replacing_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include "util/errors.hpp"

namespace shadelab {
namespace {

std::string reason(int error) {
    return std::strerror(error);
}

}  // namespace

ReplacingFile::ReplacingFile(const std::filesystem::path& path) : path_(path) {
    static std::atomic<unsigned> counter{0};
    // Hidden, in the same folder (rename only replaces atomically within one file system), and
    // unique per process and call; O_EXCL never reuses a file that is already there.
    // The name is shortened so that a name near the length limit still gets a temporary.
    std::string prefix = ".";
    prefix += path.filename().string().substr(0, 200);
    prefix += ".tmp-" + std::to_string(::getpid()) + "-";
    for (int attempt = 0; attempt < 100; ++attempt) {
        temporary_ = path.parent_path() / (prefix + std::to_string(counter++));
        // 0666 before the umask, as for any newly created file.
        fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd_ >= 0 || errno != EEXIST) {
            break;
        }
    }
    if (fd_ < 0) {
        throw UserError(path_.string() + ": cannot be written: " + reason(errno));
    }
}

ReplacingFile::~ReplacingFile() {
    if (!committed_) {
        closeTemporary();
        ::unlink(temporary_.c_str());
    }
}

void ReplacingFile::write(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t written = ::write(fd_, bytes, size);
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            throw UserError(path_.string() + ": write failed: " + reason(errno));
        }
        bytes += written;
        size -= static_cast<std::size_t>(written);
    }
}

void ReplacingFile::commit() {
    const int fd = fd_;
    fd_ = -1;
    // close() is where some file systems (NFS) report a failed write.
    if (::close(fd) != 0) {
        throw UserError(path_.string() + ": write failed: " + reason(errno));
    }
    if (::rename(temporary_.c_str(), path_.c_str()) != 0) {
        throw UserError(path_.string() + ": cannot be written: " + reason(errno));
    }
    committed_ = true;
}

void ReplacingFile::closeTemporary() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
}

}  // namespace shadelab
