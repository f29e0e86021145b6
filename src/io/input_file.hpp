#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "io/file_descriptor.hpp"

namespace shadelab {

// A file the user named (a model, a material library, an image), open for reading.
struct InputFile {
    FileDescriptor descriptor;
    std::uint64_t size = 0;
};

// The one way shadelab opens its inputs. Opens `path` without waiting, then refuses anything but
// a regular file before a byte is read, with one UserError line that names the file by `label`
// and says what it is:
//   "<label>: no such file", "<label>: is a directory",
//   "<label>: is a named pipe (FIFO), not a regular file" (likewise a socket, a character
//   device such as /dev/zero, a block device), "<label>: cannot be read: <reason>".
// A pipe would block open() until a writer came, a device never ends or waits for a person, so
// neither can be an input: only regular files are read, with blocking reads restored.
InputFile openInputFile(const std::filesystem::path& path, const std::string& label);

// The whole contents of openInputFile(path, label); same errors. The size is only a hint (the
// file may grow while it is read), so this reads until the end.
std::string readInputFile(const std::filesystem::path& path, const std::string& label);

// Throws "<label>: cannot be read: <reason>" (or "no such file", "is a directory") for errno.
[[noreturn]] void throwCannotRead(const std::string& label, int error);

}  // namespace shadelab
