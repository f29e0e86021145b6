#pragma once

// The few unbuffered file operations shadelab needs, on POSIX and on Windows (whose C runtime
// has the same calls with a leading underscore and wide-character paths). Unbuffered calls
// rather than iostreams because they tell *why* something failed (errno), which every
// one-line error message names.

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

#if defined(_WIN32)
#include <fcntl.h>
#include <io.h>
#include <process.h>
#include <sys/stat.h>
#include <sys/types.h>
#else
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace shadelab {

// What fstat says about an open file.
struct FileKind {
    bool directory = false;
    bool device = false;   // character or block device: never ends, or waits for a person
    bool regular = false;  // a plain file (not a pipe): its size is known
    std::uint64_t size = 0;
};

// Owns one file descriptor; closes it on every way out.
class FileDescriptor {
  public:
    FileDescriptor() = default;
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() { close(); }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    FileDescriptor(FileDescriptor&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
    FileDescriptor& operator=(FileDescriptor&& other) noexcept {
        if (this != &other) {
            close();
            fd_ = other.fd_;
            other.fd_ = -1;
        }
        return *this;
    }

    int get() const { return fd_; }
    bool valid() const { return fd_ >= 0; }

    // Opens an existing file for reading; invalid with errno set on failure.
    static FileDescriptor openForReading(const std::filesystem::path& path) {
#if defined(_WIN32)
        return FileDescriptor(::_wopen(path.c_str(), _O_RDONLY | _O_BINARY));
#else
        return FileDescriptor(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
#endif
    }

    // Creates a file that must not exist yet (EEXIST otherwise), for writing.
    static FileDescriptor createNew(const std::filesystem::path& path) {
#if defined(_WIN32)
        return FileDescriptor(::_wopen(path.c_str(), _O_WRONLY | _O_CREAT | _O_EXCL | _O_BINARY,
                                       _S_IREAD | _S_IWRITE));
#else
        // 0666 before the umask, as for any newly created file.
        return FileDescriptor(::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666));
#endif
    }

    // fstat; false with errno set on failure.
    bool kind(FileKind& out) const {
#if defined(_WIN32)
        struct _stat64 info {};
        if (::_fstat64(fd_, &info) != 0) {
            return false;
        }
        const auto type = info.st_mode & _S_IFMT;
        out.directory = type == _S_IFDIR;
        out.device = type == _S_IFCHR;
        out.regular = type == _S_IFREG;
#else
        struct stat info {};
        if (::fstat(fd_, &info) != 0) {
            return false;
        }
        out.directory = S_ISDIR(info.st_mode);
        out.device = S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode);
        out.regular = S_ISREG(info.st_mode);
#endif
        out.size = out.regular ? static_cast<std::uint64_t>(info.st_size) : 0;
        return true;
    }

    // Reads up to `size` bytes; 0 at the end; -1 with errno set on failure (EINTR retried).
    long long read(void* buffer, std::size_t size) const {
        for (;;) {
#if defined(_WIN32)
            const long long got =
                ::_read(fd_, buffer, static_cast<unsigned>(std::min<std::size_t>(size, INT_MAX)));
#else
            const long long got = ::read(fd_, buffer, size);
#endif
            if (got >= 0 || errno != EINTR) {
                return got;
            }
        }
    }

    // Writes up to `size` bytes; how many, or -1 with errno set on failure (EINTR retried).
    long long write(const void* data, std::size_t size) const {
        for (;;) {
#if defined(_WIN32)
            const long long written =
                ::_write(fd_, data, static_cast<unsigned>(std::min<std::size_t>(size, INT_MAX)));
#else
            const long long written = ::write(fd_, data, size);
#endif
            if (written >= 0 || errno != EINTR) {
                return written;
            }
        }
    }

    // Closes now; false with errno set if the close reported an error (some file systems,
    // NFS among them, report a failed write only here).
    bool close() {
        if (fd_ < 0) {
            return true;
        }
        const int fd = fd_;
        fd_ = -1;
#if defined(_WIN32)
        return ::_close(fd) == 0;
#else
        return ::close(fd) == 0;
#endif
    }

  private:
    int fd_ = -1;
};

inline int currentProcessId() {
#if defined(_WIN32)
    return ::_getpid();
#else
    return static_cast<int>(::getpid());
#endif
}

// The text of an errno value ("Permission denied").
inline std::string errnoMessage(int error) {
    return std::generic_category().message(error);
}

}  // namespace shadelab
