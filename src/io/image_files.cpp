#include "io/image_files.hpp"

#include <cctype>

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <sstream>

#include <stb_image_write.h>

#include "io/input_file.hpp"
#include "io/replacing_file.hpp"
#include "util/errors.hpp"

namespace shadelab {

std::optional<ImageFileKind> imageFileKind(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension) {
        c = char(std::tolower(static_cast<unsigned char>(c)));
    }
    if (extension == ".png") {
        return ImageFileKind::Png;
    }
    if (extension == ".pfm") {
        return ImageFileKind::Pfm;
    }
    return std::nullopt;
}

namespace {

// std::byteswap is C++23; compilers turn this into one instruction.
std::uint32_t byteSwapped(std::uint32_t v) {
    return (v >> 24) | ((v >> 8) & 0x0000FF00u) | ((v << 8) & 0x00FF0000u) | (v << 24);
}

std::string label(const std::filesystem::path& path) {
    return path.string();
}

}  // namespace

void writePng(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
              const std::vector<std::uint8_t>& rgba) {
    std::vector<std::uint8_t> rgb(std::size_t(width) * height * 3);
    for (std::size_t i = 0, n = std::size_t(width) * height; i < n; ++i) {
        std::memcpy(&rgb[i * 3], &rgba[i * 4], 3);
    }
    // Encode in memory, then write it ourselves so that failures report errno.
    std::vector<char> encoded;
    const auto append = [](void* context, void* data, int size) {
        auto* bytes = static_cast<std::vector<char>*>(context);
        bytes->insert(bytes->end(), static_cast<char*>(data), static_cast<char*>(data) + size);
    };
    if (!stbi_write_png_to_func(append, &encoded, int(width), int(height), 3, rgb.data(),
                                int(width) * 3)) {
        throw UserError(label(path) + ": PNG encoding failed");
    }
    ReplacingFile out(path);
    out.write(encoded.data(), encoded.size());
    out.commit();
}

std::vector<std::uint8_t> encodePng(std::uint32_t width, std::uint32_t height, int channels,
                                    const std::vector<std::uint8_t>& pixels) {
    std::vector<std::uint8_t> encoded;
    const auto append = [](void* context, void* data, int size) {
        auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
        bytes->insert(bytes->end(), static_cast<std::uint8_t*>(data),
                      static_cast<std::uint8_t*>(data) + size);
    };
    if (pixels.size() != std::size_t(width) * height * std::size_t(channels) ||
        !stbi_write_png_to_func(append, &encoded, int(width), int(height), channels, pixels.data(),
                                int(width) * channels)) {
        throw UserError("PNG encoding failed");
    }
    return encoded;
}

void writePfm(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
              const std::vector<float>& rgba) {
    static_assert(std::endian::native == std::endian::little, "PFM writer assumes little endian");
    ReplacingFile out(path);
    // A negative scale marks little-endian data.
    out.write("PF\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n");
    std::vector<float> row(std::size_t(width) * 3);
    for (std::uint32_t y = height; y-- > 0;) {
        for (std::uint32_t x = 0; x < width; ++x) {
            std::memcpy(&row[std::size_t(x) * 3], &rgba[(std::size_t(y) * width + x) * 4],
                        3 * sizeof(float));
        }
        out.write(row.data(), row.size() * sizeof(float));
    }
    out.commit();
}

PfmImage readPfm(const std::filesystem::path& path) {
    // Read whole through openInputFile, so a pipe or device named as an image is refused at
    // once instead of blocking or never ending.
    std::istringstream in(readInputFile(path, label(path)), std::ios::binary);
    std::string magic;
    long long width = 0;
    long long height = 0;
    double scale = 0;
    in >> magic >> width >> height >> scale;
    if (!in || magic != "PF" || width <= 0 || height <= 0 || width > 65536 || height > 65536 ||
        scale == 0) {
        throw UserError(label(path) + ": not a colour PFM file");
    }
    in.get();  // the single whitespace byte after the header
    PfmImage image;
    image.width = std::uint32_t(width);
    image.height = std::uint32_t(height);
    image.rgb.resize(std::size_t(width) * std::size_t(height) * 3);
    const std::size_t rowFloats = std::size_t(width) * 3;
    for (std::uint32_t y = image.height; y-- > 0;) {
        in.read(reinterpret_cast<char*>(&image.rgb[y * rowFloats]),
                std::streamsize(rowFloats * sizeof(float)));
    }
    if (!in) {
        throw UserError(label(path) + ": truncated PFM file");
    }
    const bool fileLittleEndian = scale < 0;
    if (fileLittleEndian != (std::endian::native == std::endian::little)) {
        for (float& value : image.rgb) {
            value = std::bit_cast<float>(byteSwapped(std::bit_cast<std::uint32_t>(value)));
        }
    }
    return image;
}

}  // namespace shadelab
