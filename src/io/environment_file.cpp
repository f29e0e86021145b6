#include "io/environment_file.hpp"

#include <stb_image.h>
#include <tinyexr.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "io/file_descriptor.hpp"
#include "io/input_file.hpp"
#include "util/errors.hpp"

namespace shadelab {

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension) {
        c = char(std::tolower(static_cast<unsigned char>(c)));
    }
    return extension;
}

// The whole file, read only if it is a regular file (openInputFile: a FIFO or a device is
// refused before a byte is read) of a plausible size.
std::vector<unsigned char> readRegularFile(const std::filesystem::path& path,
                                           const std::string& label) {
    const InputFile input = openInputFile(path, label);
    const FileDescriptor& file = input.descriptor;
    if (input.size == 0) {
        throw UserError(label + ": empty file");
    }
    if (input.size > kMaxEnvironmentFileBytes) {
        throw UserError(label + ": file larger than 1 GiB");
    }
    std::vector<unsigned char> bytes(static_cast<std::size_t>(input.size));
    std::size_t used = 0;
    while (used < bytes.size()) {
        const long long got = file.read(bytes.data() + used, bytes.size() - used);
        if (got < 0) {
            throwCannotRead(label, errno);
        }
        if (got == 0) {
            break;  // shrank while reading
        }
        used += static_cast<std::size_t>(got);
    }
    bytes.resize(used);
    return bytes;
}

void checkDeclaredSize(long long width, long long height, const std::string& label) {
    if (width <= 0 || height <= 0) {
        throw UserError(label + ": zero-sized image (" + std::to_string(width) + "x" +
                        std::to_string(height) + ")");
    }
    if (width > kMaxEnvironmentWidth || height > kMaxEnvironmentHeight) {
        throw UserError(label + ": declared size " + std::to_string(width) + "x" +
                        std::to_string(height) + " exceeds " +
                        std::to_string(kMaxEnvironmentWidth) + "x" +
                        std::to_string(kMaxEnvironmentHeight));
    }
}

// Radiance must be finite and non-negative; the first bad texel is named.
void checkTexels(const FloatImage& image, const std::string& label) {
    for (std::size_t i = 0; i < image.rgb.size(); ++i) {
        const float value = image.rgb[i];
        if (!std::isfinite(value) || value < 0.0f) {
            const std::size_t texel = i / 3;
            throw UserError(label + ": texel (" + std::to_string(texel % image.width) + ", " +
                            std::to_string(texel / image.width) + ") is " +
                            (std::isfinite(value) ? "negative" : "not finite"));
        }
    }
}

// stb_image reads past the end of a memory buffer as zeros, so a truncated uncompressed
// .hdr would decode "successfully". Reading through callbacks tells: a read asked for at
// the very end of the data means the decoder wanted more bytes than the file has.
struct CallbackReader {
    const std::vector<unsigned char>* bytes = nullptr;
    std::size_t position = 0;
    bool readPastEnd = false;
};

int readCallback(void* user, char* data, int size) {
    auto* reader = static_cast<CallbackReader*>(user);
    const std::size_t left = reader->bytes->size() - reader->position;
    if (left == 0) {
        reader->readPastEnd = true;
        return 0;
    }
    const std::size_t count = std::min<std::size_t>(left, std::size_t(size));
    std::copy_n(reader->bytes->data() + reader->position, count, data);
    reader->position += count;
    return int(count);
}

void skipCallback(void* user, int n) {
    auto* reader = static_cast<CallbackReader*>(user);
    const long long target = (long long)reader->position + n;
    reader->position =
        std::size_t(std::clamp<long long>(target, 0, (long long)reader->bytes->size()));
}

int eofCallback(void* user) {
    const auto* reader = static_cast<const CallbackReader*>(user);
    return reader->position >= reader->bytes->size() ? 1 : 0;
}

FloatImage decodeHdr(const std::vector<unsigned char>& bytes, const std::string& label) {
    const int length = int(bytes.size());  // <= 1 GiB
    if (!stbi_is_hdr_from_memory(bytes.data(), length)) {
        throw UserError(label + ": not a Radiance .hdr file (no #?RADIANCE or #?RGBE header)");
    }
    int width = 0;
    int height = 0;
    int channels = 0;
    if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels)) {
        throw UserError(label + ": malformed .hdr header: " + stbi_failure_reason());
    }
    checkDeclaredSize(width, height, label);
    CallbackReader reader{&bytes};
    const stbi_io_callbacks callbacks{readCallback, skipCallback, eofCallback};
    const std::unique_ptr<float, decltype(&stbi_image_free)> texels(
        stbi_loadf_from_callbacks(&callbacks, &reader, &width, &height, &channels, 3),
        &stbi_image_free);
    if (!texels) {
        throw UserError(label + ": malformed .hdr: " + stbi_failure_reason());
    }
    if (reader.readPastEnd) {
        throw UserError(label + ": truncated .hdr (the pixel data ends early)");
    }
    FloatImage image;
    image.width = std::uint32_t(width);
    image.height = std::uint32_t(height);
    image.rgb.assign(texels.get(), texels.get() + std::size_t(width) * std::size_t(height) * 3);
    return image;
}

std::string exrMessage(const char* error) {
    std::string message = error != nullptr ? error : "unknown error";
    FreeEXRErrorMessage(error);
    // tinyexr's messages sometimes end in a newline; the error stays one line.
    for (char& c : message) {
        if (c == '\n' || c == '\r') {
            c = ' ';
        }
    }
    while (!message.empty() && message.back() == ' ') {
        message.pop_back();
    }
    return message;
}

FloatImage decodeExr(const std::vector<unsigned char>& bytes, const std::string& label) {
    EXRVersion version{};
    if (ParseEXRVersionFromMemory(&version, bytes.data(), bytes.size()) != TINYEXR_SUCCESS) {
        throw UserError(label + ": not an OpenEXR file (bad magic number or version)");
    }
    if (version.multipart || version.non_image) {
        throw UserError(label + ": multi-part and deep OpenEXR files are not supported");
    }
    EXRHeader header;
    InitEXRHeader(&header);
    const char* error = nullptr;
    if (ParseEXRHeaderFromMemory(&header, &version, bytes.data(), bytes.size(), &error) !=
        TINYEXR_SUCCESS) {
        // A header that fails half way holds what was parsed before the failure.
        FreeEXRHeader(&header);
        throw UserError(label + ": malformed OpenEXR header: " + exrMessage(error));
    }
    const long long width = (long long)header.data_window.max_x - header.data_window.min_x + 1;
    const long long height = (long long)header.data_window.max_y - header.data_window.min_y + 1;
    FreeEXRHeader(&header);
    checkDeclaredSize(width, height, label);

    float* rgba = nullptr;
    int decodedWidth = 0;
    int decodedHeight = 0;
    if (LoadEXRFromMemory(&rgba, &decodedWidth, &decodedHeight, bytes.data(), bytes.size(),
                          &error) != TINYEXR_SUCCESS) {
        throw UserError(label + ": malformed OpenEXR: " + exrMessage(error));
    }
    const std::unique_ptr<float, decltype(&std::free)> owned(rgba, &std::free);
    checkDeclaredSize(decodedWidth, decodedHeight, label);
    FloatImage image;
    image.width = std::uint32_t(decodedWidth);
    image.height = std::uint32_t(decodedHeight);
    const std::size_t texels = std::size_t(decodedWidth) * std::size_t(decodedHeight);
    image.rgb.resize(texels * 3);
    for (std::size_t i = 0; i < texels; ++i) {
        for (std::size_t c = 0; c < 3; ++c) {
            image.rgb[3 * i + c] = rgba[4 * i + c];
        }
    }
    return image;
}

}  // namespace

FloatImage readEnvironmentFile(const std::filesystem::path& path) {
    const std::string label = path.string();
    const std::string extension = lowerExtension(path);
    if (extension != ".hdr" && extension != ".exr") {
        throw UserError(label + ": environment maps must be .hdr or .exr files");
    }
    const std::vector<unsigned char> bytes = readRegularFile(path, label);
    FloatImage image = extension == ".hdr" ? decodeHdr(bytes, label) : decodeExr(bytes, label);
    checkTexels(image, label);
    return image;
}

}  // namespace shadelab
