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

// What fstat says an open file is.
enum class FileType { regular, directory, fifo, socket, characterDevice, blockDevice, other };

struct FileKind {
    FileType type = FileType::other;
    std::uint64_t size = 0;  // regular files only: pipes and devices have no size
    bool regular() const { return type == FileType::regular; }
};

// "a named pipe (FIFO)", "a directory", ...: what an error message calls each type.
inline const char* describeFileType(FileType type) {
    switch (type) {
        case FileType::regular:
            return "a regular file";
        case FileType::directory:
            return "a directory";
        case FileType::fifo:
            return "a named pipe (FIFO)";
        case FileType::socket:
            return "a socket";
        case FileType::characterDevice:
            return "a character device";
        case FileType::blockDevice:
            return "a block device";
        case FileType::other:
            break;
    }
    return "not a regular file";
}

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

    // Opens an existing file for reading without waiting; invalid with errno set on failure.
    // O_NONBLOCK makes open() return at once for a named pipe without a writer (a plain open
    // waits for one forever) and for devices that wait for a carrier; O_NOCTTY keeps a terminal
    // from becoming the controlling one. Reads stay non-blocking until makeReadsBlocking().
    // Windows has neither flag, nor FIFOs in the file system.
    static FileDescriptor openForReading(const std::filesystem::path& path) {
#if defined(_WIN32)
        return FileDescriptor(::_wopen(path.c_str(), _O_RDONLY | _O_BINARY));
#else
        return FileDescriptor(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
#endif
    }

    // Clears O_NONBLOCK (see openForReading); false with errno set on failure.
    bool makeReadsBlocking() const {
#if defined(_WIN32)
        return true;
#else
        const int flags = ::fcntl(fd_, F_GETFL);
        return flags >= 0 && ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK) == 0;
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
        out.type = fileTypeOf(info.st_mode);
#else
        struct stat info {};
        if (::fstat(fd_, &info) != 0) {
            return false;
        }
        out.type = fileTypeOf(info.st_mode);
#endif
        out.size = out.regular() ? static_cast<std::uint64_t>(info.st_size) : 0;
        return true;
    }

    // The type of whatever `path` names (following links), for files open() refuses, such as
    // sockets (ENXIO); false with errno set if there is nothing there.
    static bool typeAt(const std::filesystem::path& path, FileType& out) {
#if defined(_WIN32)
        struct _stat64 info {};
        if (::_wstat64(path.c_str(), &info) != 0) {
            return false;
        }
#else
        struct stat info {};
        if (::stat(path.c_str(), &info) != 0) {
            return false;
        }
#endif
        out = fileTypeOf(info.st_mode);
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
    static FileType fileTypeOf(unsigned mode) {
#if defined(_WIN32)
        switch (mode & _S_IFMT) {
            case _S_IFREG:
                return FileType::regular;
            case _S_IFDIR:
                return FileType::directory;
            case _S_IFCHR:
                return FileType::characterDevice;
            case _S_IFIFO:
                return FileType::fifo;
            default:
                return FileType::other;
        }
#else
        if (S_ISREG(mode))
            return FileType::regular;
        if (S_ISDIR(mode))
            return FileType::directory;
        if (S_ISFIFO(mode))
            return FileType::fifo;
        if (S_ISSOCK(mode))
            return FileType::socket;
        if (S_ISCHR(mode))
            return FileType::characterDevice;
        if (S_ISBLK(mode))
            return FileType::blockDevice;
        return FileType::other;
#endif
    }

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
