#include "io/environment_file.hpp"

#include <stb_image.h>
#include <tinyexr.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <span>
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

// A declared size the file's bytes cannot encode is refused before anything of that size is
// allocated: a small hostile file could otherwise ask for gigabytes. `texelsPerByte` is the most
// texels one byte of the format can encode.
void checkSizeFitsFile(long long width, long long height, std::size_t fileBytes,
                       long long texelsPerByte, const std::string& label) {
    if (width * height > texelsPerByte * (long long)fileBytes) {
        throw UserError(label + ": declared size " + std::to_string(width) + "x" +
                        std::to_string(height) + " is more than a file of " +
                        std::to_string(fileBytes) + " bytes can hold");
    }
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
    std::span<const unsigned char> bytes;
    std::size_t position = 0;
    bool readPastEnd = false;
};

int readCallback(void* user, char* data, int size) {
    auto* reader = static_cast<CallbackReader*>(user);
    const std::size_t left = reader->bytes.size() - reader->position;
    if (left == 0) {
        // Past the end. Returning 0 would make stb_image read zeros from here on, and a zero
        // run-length byte advances nothing: its RLE loop would spin for ever. 0xFF bytes
        // (runs of 127) either overrun the scanline, an error, or move on.
        reader->readPastEnd = true;
        std::fill_n(data, size, char(0xFF));
        return size;
    }
    const std::size_t count = std::min<std::size_t>(left, std::size_t(size));
    std::copy_n(reader->bytes.data() + reader->position, count, data);
    reader->position += count;
    return int(count);
}

void skipCallback(void* user, int n) {
    auto* reader = static_cast<CallbackReader*>(user);
    const long long target = (long long)reader->position + n;
    reader->position =
        std::size_t(std::clamp<long long>(target, 0, (long long)reader->bytes.size()));
}

int eofCallback(void* user) {
    const auto* reader = static_cast<const CallbackReader*>(user);
    return reader->position >= reader->bytes.size() ? 1 : 0;
}

FloatImage decodeHdr(std::span<const unsigned char> bytes, const std::string& label) {
    if (bytes.size() > kMaxEnvironmentFileBytes) {
        throw UserError(label + ": file larger than 1 GiB");
    }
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
    // A run-length encoded scanline needs at least two bytes per run of 127 values of each of
    // its four components: at most 127 / 8 texels a byte (flat texels take four bytes each).
    checkSizeFitsFile(width, height, bytes.size(), 16, label);
    CallbackReader reader{bytes};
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

// Frees what tinyexr allocated for a header and an image on every path, the error paths
// included (tinyexr's own LoadEXRFromMemory leaks both when decoding fails).
struct ExrHeaderOwner {
    EXRHeader header;
    ExrHeaderOwner() { InitEXRHeader(&header); }
    ~ExrHeaderOwner() { FreeEXRHeader(&header); }
    ExrHeaderOwner(const ExrHeaderOwner&) = delete;
    ExrHeaderOwner& operator=(const ExrHeaderOwner&) = delete;
};

// Only a successfully decoded image is freed: when LoadEXRImageFromMemory fails it has freed
// its buffers itself, and the pointers it leaves behind are dangling.
struct ExrImageOwner {
    EXRImage image;
    bool decoded = false;
    ExrImageOwner() { InitEXRImage(&image); }
    ~ExrImageOwner() {
        if (decoded) {
            FreeEXRImage(&image);
        }
    }
    ExrImageOwner(const ExrImageOwner&) = delete;
    ExrImageOwner& operator=(const ExrImageOwner&) = delete;
};

// Which decoded channels give red, green and blue: R, G and B, or one channel of any name as
// grey. Each must hold floats (halves are decoded as floats; 32-bit integers are refused).
std::array<int, 3> rgbChannels(const EXRHeader& header, const std::string& label) {
    std::array<int, 3> found{-1, -1, -1};
    if (header.num_channels == 1) {
        found = {0, 0, 0};
    } else {
        for (int c = 0; c < header.num_channels; ++c) {
            const std::string name = header.channels[c].name;
            for (int i = 0; i < 3; ++i) {
                if (name == std::string(1, "RGB"[i])) {
                    found[std::size_t(i)] = c;
                }
            }
        }
    }
    for (int i = 0; i < 3; ++i) {
        const int c = found[std::size_t(i)];
        if (c < 0) {
            throw UserError(label + ": OpenEXR file without an " + std::string(1, "RGB"[i]) +
                            " channel");
        }
        if (header.requested_pixel_types[c] != TINYEXR_PIXELTYPE_FLOAT) {
            // Named by its role: the file's own names may hold any bytes.
            const std::string role = header.num_channels == 1 ? "grey" : std::string(1, "RGB"[i]);
            throw UserError(label + ": OpenEXR " + role + " channel holds integers, not radiance");
        }
    }
    return found;
}

FloatImage decodeExr(std::span<const unsigned char> bytes, const std::string& label) {
    EXRVersion version{};
    if (ParseEXRVersionFromMemory(&version, bytes.data(), bytes.size()) != TINYEXR_SUCCESS) {
        throw UserError(label + ": not an OpenEXR file (bad magic number or version)");
    }
    if (version.multipart || version.non_image) {
        throw UserError(label + ": multi-part and deep OpenEXR files are not supported");
    }
    ExrHeaderOwner owner;
    EXRHeader& header = owner.header;
    const char* error = nullptr;
    if (ParseEXRHeaderFromMemory(&header, &version, bytes.data(), bytes.size(), &error) !=
        TINYEXR_SUCCESS) {
        // A header that fails half way holds what was parsed before the failure: the owner
        // frees it.
        throw UserError(label + ": malformed OpenEXR header: " + exrMessage(error));
    }
    const long long width = (long long)header.data_window.max_x - header.data_window.min_x + 1;
    const long long height = (long long)header.data_window.max_y - header.data_window.min_y + 1;
    checkDeclaredSize(width, height, label);
    // Deflate (ZIP, PIZ) expands one byte into at most 1032, two of them a half texel of one
    // channel: no OpenEXR file holds more than about 516 texels a byte.
    checkSizeFitsFile(width, height, bytes.size(), 1024, label);
    for (int c = 0; c < header.num_channels; ++c) {
        if (header.pixel_types[c] == TINYEXR_PIXELTYPE_HALF) {
            header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;
        }
    }
    const std::array<int, 3> channels = rgbChannels(header, label);

    ExrImageOwner decoded;
    const EXRImage& exr = decoded.image;
    // tinyexr 1.0.1 frees a failed decode's planes with FreeEXRImage, which frees as many
    // planes as num_channels says, and sets that only on success: set here, the planes of a
    // truncated file are freed instead of leaked.
    decoded.image.num_channels = header.num_channels;
    if (LoadEXRImageFromMemory(&decoded.image, &header, bytes.data(), bytes.size(), &error) !=
        TINYEXR_SUCCESS) {
        throw UserError(label + ": malformed OpenEXR: " + exrMessage(error));
    }
    decoded.decoded = true;
    checkDeclaredSize(exr.width, exr.height, label);
    FloatImage image;
    image.width = std::uint32_t(exr.width);
    image.height = std::uint32_t(exr.height);
    image.rgb.assign(std::size_t(exr.width) * std::size_t(exr.height) * 3, 0.0f);
    // Channel `c` of `planes` at `source`, to texel (x, y) of the image.
    const auto copyTexel = [&](unsigned char** planes, std::size_t source, long long x,
                               long long y) {
        const std::size_t target = (std::size_t(y) * image.width + std::size_t(x)) * 3;
        for (std::size_t i = 0; i < 3; ++i) {
            image.rgb[target + i] = reinterpret_cast<const float*>(planes[channels[i]])[source];
        }
    };
    if (exr.images != nullptr) {
        for (long long y = 0; y < exr.height; ++y) {
            for (long long x = 0; x < exr.width; ++x) {
                copyTexel(exr.images, std::size_t(y * exr.width + x), x, y);
            }
        }
    } else if (exr.tiles != nullptr && header.tiled) {
        // Each tile's planes are tile_size_x texels wide; edge tiles use part of them.
        const long long tileWidth = header.tile_size_x;
        const long long tileHeight = header.tile_size_y;
        for (int t = 0; t < exr.num_tiles; ++t) {
            const EXRTile& tile = exr.tiles[t];
            if (tile.level_x != 0 || tile.level_y != 0 || tile.images == nullptr) {
                continue;  // only the full-resolution level is the map
            }
            const long long usedWidth = std::min<long long>(tile.width, tileWidth);
            const long long usedHeight = std::min<long long>(tile.height, tileHeight);
            for (long long j = 0; j < usedHeight; ++j) {
                for (long long i = 0; i < usedWidth; ++i) {
                    const long long x = (long long)tile.offset_x * tileWidth + i;
                    const long long y = (long long)tile.offset_y * tileHeight + j;
                    if (x >= 0 && y >= 0 && x < exr.width && y < exr.height) {
                        copyTexel(tile.images, std::size_t(j * tileWidth + i), x, y);
                    }
                }
            }
        }
    } else {
        throw UserError(label + ": malformed OpenEXR: no pixel data");
    }
    return image;
}

}  // namespace

FloatImage decodeEnvironmentFile(std::span<const unsigned char> bytes, EnvironmentFileFormat format,
                                 const std::string& label) {
    if (bytes.empty()) {
        throw UserError(label + ": empty file");
    }
    FloatImage image =
        format == EnvironmentFileFormat::Hdr ? decodeHdr(bytes, label) : decodeExr(bytes, label);
    checkTexels(image, label);
    return image;
}

FloatImage readEnvironmentFile(const std::filesystem::path& path) {
    const std::string label = path.string();
    const std::string extension = lowerExtension(path);
    if (extension != ".hdr" && extension != ".exr") {
        throw UserError(label + ": environment maps must be .hdr or .exr files");
    }
    const std::vector<unsigned char> bytes = readRegularFile(path, label);
    return decodeEnvironmentFile(
        bytes, extension == ".hdr" ? EnvironmentFileFormat::Hdr : EnvironmentFileFormat::Exr,
        label);
}

}  // namespace shadelab
