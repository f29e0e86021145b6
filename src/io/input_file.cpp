#include "io/input_file.hpp"

#include <cerrno>
#include <system_error>

#include "util/errors.hpp"

namespace shadelab {
namespace {

[[noreturn]] void throwNotRegular(const std::string& label, FileType type) {
    if (type == FileType::directory) {
        throw UserError(label + ": is a directory");
    }
    throw UserError(label + ": is " + describeFileType(type) + ", not a regular file");
}

}  // namespace

void throwCannotRead(const std::string& label, int error) {
    if (error == ENOENT) {
        throw UserError(label + ": no such file");
    }
    if (error == EISDIR) {
        throw UserError(label + ": is a directory");
    }
    throw UserError(label + ": cannot be read: " + errnoMessage(error));
}

InputFile openInputFile(const std::filesystem::path& path, const std::string& label) {
    InputFile file;
    file.descriptor = FileDescriptor::openForReading(path);
    if (!file.descriptor.valid()) {
        const int error = errno;
        // open() refuses a UNIX socket (ENXIO) and, on Windows, a folder (EACCES): say what
        // the path is rather than what open() made of it.
        FileType type = FileType::other;
        if (error != ENOENT && FileDescriptor::typeAt(path, type) && type != FileType::regular) {
            throwNotRegular(label, type);
        }
        throwCannotRead(label, error);
    }
    FileKind kind;
    if (!file.descriptor.kind(kind)) {
        throwCannotRead(label, errno);
    }
    if (!kind.regular()) {
        throwNotRegular(label, kind.type);
    }
    // Regular files never block anyway; cleared so the descriptor behaves like any other for
    // whoever reads it (a file on a FUSE or network file system may honour the flag).
    if (!file.descriptor.makeReadsBlocking()) {
        throwCannotRead(label, errno);
    }
    file.size = kind.size;
    return file;
}

std::string readInputFile(const std::filesystem::path& path, const std::string& label) {
    const InputFile file = openInputFile(path, label);
    std::string content;
    content.resize(static_cast<std::size_t>(file.size) + 1);
    std::size_t used = 0;
    for (;;) {
        if (used == content.size()) {
            content.resize(content.size() * 2);
        }
        const long long got = file.descriptor.read(content.data() + used, content.size() - used);
        if (got < 0) {
            throwCannotRead(label, errno);
        }
        if (got == 0) {
            break;
        }
        used += static_cast<std::size_t>(got);
    }
    content.resize(used);
    return content;
}

}  // namespace shadelab
