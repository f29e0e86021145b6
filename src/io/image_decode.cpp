#include "io/image_decode.hpp"

#include <cstdio>
#include <cstring>
#include <memory>

#include <stb_image.h>

#include "io/file_descriptor.hpp"
#include "io/input_file.hpp"
#include "util/errors.hpp"

namespace shadelab {

namespace {

struct StbFree {
    void operator()(void* pixels) const { stbi_image_free(pixels); }
};

std::string sizeText(int width, int height) {
    return std::to_string(width) + " x " + std::to_string(height);
}

// The size a PNG's IHDR declares, read directly: stb_image refuses very large PNGs in
// stbi_info already, without saying how large they claim to be.
bool declaredPngSize(std::span<const std::uint8_t> bytes, std::uint64_t& width,
                     std::uint64_t& height) {
    static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (bytes.size() < 24 || std::memcmp(bytes.data(), signature, 8) != 0 ||
        std::memcmp(bytes.data() + 12, "IHDR", 4) != 0) {
        return false;
    }
    const auto bigEndian = [&](std::size_t at) {
        return (std::uint64_t(bytes[at]) << 24) | (std::uint64_t(bytes[at + 1]) << 16) |
               (std::uint64_t(bytes[at + 2]) << 8) | std::uint64_t(bytes[at + 3]);
    };
    width = bigEndian(16);
    height = bigEndian(20);
    return true;
}

// Whether every chunk of a PNG (signature already checked) lies within the file, up to IEND.
// stb_image grows its buffer to a chunk's declared length before it reads the chunk, so one
// length field of a corrupt file would make it allocate gigabytes.
bool pngChunksFit(std::span<const std::uint8_t> bytes) {
    std::size_t at = 8;
    while (bytes.size() - at >= 8) {
        const std::uint64_t length =
            (std::uint64_t(bytes[at]) << 24) | (std::uint64_t(bytes[at + 1]) << 16) |
            (std::uint64_t(bytes[at + 2]) << 8) | std::uint64_t(bytes[at + 3]);
        // Length, type, data, CRC.
        if (length + 12 > bytes.size() - at) {
            return false;
        }
        if (std::memcmp(bytes.data() + at + 4, "IEND", 4) == 0) {
            return true;
        }
        at += std::size_t(length) + 12;
    }
    return true;
}

bool withinLimits(std::uint64_t width, std::uint64_t height) {
    return width <= ImageLimits::kMaxSide && height <= ImageLimits::kMaxSide &&
           width * height <= ImageLimits::kMaxTexels;
}

std::string overLimit(std::uint64_t width, std::uint64_t height) {
    return "declares " + std::to_string(width) + " x " + std::to_string(height) +
           " texels, more than the limit of " + std::to_string(ImageLimits::kMaxSide) +
           " a side and " + std::to_string(ImageLimits::kMaxTexels >> 20) + " Mi in all";
}

}  // namespace

bool decodeImage(std::span<const std::uint8_t> encoded, TextureImage& image, std::string& problem) {
    // stb_image takes an int length; anything larger is over the file limit anyway.
    if (encoded.empty()) {
        problem = "is empty";
        return false;
    }
    if (encoded.size() > ImageLimits::kMaxFileBytes) {
        problem = "is larger than " + std::to_string(ImageLimits::kMaxFileBytes >> 20) + " MiB";
        return false;
    }
    if (std::uint64_t pngWidth = 0, pngHeight = 0; declaredPngSize(encoded, pngWidth, pngHeight)) {
        if (pngWidth == 0 || pngHeight == 0) {
            problem = "has no texels (" + std::to_string(pngWidth) + " x " +
                      std::to_string(pngHeight) + ")";
            return false;
        }
        if (!withinLimits(pngWidth, pngHeight)) {
            problem = overLimit(pngWidth, pngHeight);
            return false;
        }
        if (!pngChunksFit(encoded)) {
            problem = "is truncated or corrupt: a PNG chunk runs past the end of the file";
            return false;
        }
    }
    const auto* bytes = reinterpret_cast<const stbi_uc*>(encoded.data());
    const int length = static_cast<int>(encoded.size());
    int width = 0;
    int height = 0;
    int channels = 0;
    if (stbi_info_from_memory(bytes, length, &width, &height, &channels) == 0) {
        problem = "is not a PNG or JPEG image, or is corrupt";
        return false;
    }
    if (width <= 0 || height <= 0) {
        problem = "has no texels (" + sizeText(width, height) + ")";
        return false;
    }
    if (!withinLimits(std::uint64_t(width), std::uint64_t(height))) {
        problem = overLimit(std::uint64_t(width), std::uint64_t(height));
        return false;
    }
    const bool sixteenBit = stbi_is_16_bit_from_memory(bytes, length) != 0;
    int decodedWidth = 0;
    int decodedHeight = 0;
    // Four channels requested: stb_image expands grey to (g, g, g, 1), grey+alpha to
    // (g, g, g, a) and RGB to (r, g, b, 1), as TextureImage specifies.
    std::unique_ptr<void, StbFree> pixels(
        sixteenBit ? static_cast<void*>(stbi_load_16_from_memory(bytes, length, &decodedWidth,
                                                                 &decodedHeight, &channels, 4))
                   : static_cast<void*>(stbi_load_from_memory(bytes, length, &decodedWidth,
                                                              &decodedHeight, &channels, 4)));
    if (!pixels) {
        const char* reason = stbi_failure_reason();
        problem = std::string("is truncated or corrupt") +
                  (reason ? std::string(" (") + reason + ")" : "");
        return false;
    }
    if (decodedWidth != width || decodedHeight != height) {
        problem = "decodes to another size than its header declares";
        return false;
    }
    image.width = std::uint32_t(width);
    image.height = std::uint32_t(height);
    image.sixteenBit = sixteenBit;
    const std::size_t size = std::size_t(width) * std::size_t(height) * 4 * (sixteenBit ? 2 : 1);
    image.pixels.resize(size);
    std::memcpy(image.pixels.data(), pixels.get(), size);
    return true;
}

bool readFileRange(const std::filesystem::path& path, std::uint64_t offset, std::uint64_t length,
                   std::vector<std::uint8_t>& out, std::string& problem) {
    // openInputFile opens without waiting and refuses pipes, devices and folders before a
    // byte is read; its one-line reason names the file, which the caller names itself.
    const std::string label = path.string();
    InputFile file;
    try {
        file = openInputFile(path, label);
    } catch (const UserError& error) {
        const std::string message = error.what();
        problem = message.rfind(label + ": ", 0) == 0 ? message.substr(label.size() + 2) : message;
        return false;
    }
    if (length == 0) {
        if (offset > file.size) {
            problem = "is shorter than expected";
            return false;
        }
        length = file.size - offset;
    }
    if (offset > file.size || length > file.size - offset) {
        problem = "is shorter than expected (truncated)";
        return false;
    }
    if (length > ImageLimits::kMaxFileBytes) {
        problem = "is larger than " + std::to_string(ImageLimits::kMaxFileBytes >> 20) + " MiB";
        return false;
    }
#if defined(_WIN32)
    const bool seeked =
        ::_lseeki64(file.descriptor.get(), static_cast<long long>(offset), SEEK_SET) >= 0;
#else
    const bool seeked = ::lseek(file.descriptor.get(), static_cast<off_t>(offset), SEEK_SET) >= 0;
#endif
    if (!seeked) {
        problem = "cannot be read: " + errnoMessage(errno);
        return false;
    }
    out.resize(length);
    std::size_t done = 0;
    while (done < length) {
        const long long got = file.descriptor.read(out.data() + done, length - done);
        if (got < 0) {
            problem = "cannot be read: " + errnoMessage(errno);
            return false;
        }
        if (got == 0) {
            problem = "is shorter than expected (truncated)";
            return false;
        }
        done += std::size_t(got);
    }
    return true;
}

}  // namespace shadelab
