#include "scene/texturetest.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include <glm/glm.hpp>

#include "io/image_files.hpp"

namespace shadelab {

namespace {

constexpr float kPi = 3.14159265358979f;

// OBJ text with texture coordinates; numbers with a fixed format, so output is reproducible.
class TexturedObj {
  public:
    void line(const std::string& text) { body_ += text + "\n"; }

    void sphere(const glm::vec3& center, float radius, int segments, int rings) {
        const int first = vertices_ + 1;
        for (int r = 0; r <= rings; ++r) {
            const float theta = kPi * float(r) / float(rings);  // from the top
            for (int s = 0; s <= segments; ++s) {
                const float phi = 2.0f * kPi * float(s) / float(segments);
                const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                                  -std::sin(theta) * std::sin(phi));
                vertex(center + radius * n, n,
                       {float(s) / float(segments), 1.0f - float(r) / float(rings)});
            }
        }
        for (int r = 0; r < rings; ++r) {
            for (int s = 0; s < segments; ++s) {
                const int a = first + r * (segments + 1) + s;
                const int b = a + segments + 1;
                face(a, b, b + 1);
                face(a, b + 1, a + 1);
            }
        }
    }

    void plane(const glm::vec3& center, float half, float uvRepeat) {
        const int first = vertices_ + 1;
        const glm::vec3 up(0, 1, 0);
        vertex(center + glm::vec3(-half, 0, half), up, {0, 0});
        vertex(center + glm::vec3(half, 0, half), up, {uvRepeat, 0});
        vertex(center + glm::vec3(half, 0, -half), up, {uvRepeat, uvRepeat});
        vertex(center + glm::vec3(-half, 0, -half), up, {0, uvRepeat});
        face(first, first + 1, first + 2);
        face(first, first + 2, first + 3);
    }

    const std::string& text() const { return body_; }

  private:
    void vertex(const glm::vec3& p, const glm::vec3& n, const glm::vec2& uv) {
        char text[160];
        std::snprintf(text, sizeof(text), "v %.6f %.6f %.6f\nvn %.6f %.6f %.6f\nvt %.6f %.6f\n",
                      p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y);
        body_ += text;
        ++vertices_;
    }
    void face(int a, int b, int c) {
        char text[128];
        std::snprintf(text, sizeof(text), "f %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a, a, b, b, b, c, c,
                      c);
        body_ += text;
    }
    std::string body_;
    int vertices_ = 0;
};

std::vector<std::uint8_t> checkerPng(std::uint32_t size) {
    std::vector<std::uint8_t> pixels(std::size_t(size) * size * 3);
    const std::uint32_t cell = size / 8;
    for (std::uint32_t y = 0; y < size; ++y) {
        for (std::uint32_t x = 0; x < size; ++x) {
            const bool even = ((x / cell) + (y / cell)) % 2 == 0;
            std::uint8_t* p = &pixels[(std::size_t(y) * size + x) * 3];
            p[0] = even ? 230 : 40;
            p[1] = even ? 200 : 90;
            p[2] = even ? 60 : 170;
        }
    }
    return encodePng(size, size, 3, pixels);
}

// Round bumps, 8 x 8 of them: a hemisphere-like height profile per cell, as normals.
std::vector<std::uint8_t> bumpNormalPng(std::uint32_t size) {
    std::vector<std::uint8_t> pixels(std::size_t(size) * size * 3);
    const float cell = float(size) / 8.0f;
    for (std::uint32_t y = 0; y < size; ++y) {
        for (std::uint32_t x = 0; x < size; ++x) {
            // Position in the cell, -1 ... 1; y up the image.
            const float u = 2.0f * std::fmod(float(x) + 0.5f, cell) / cell - 1.0f;
            const float v = -(2.0f * std::fmod(float(y) + 0.5f, cell) / cell - 1.0f);
            const float r2 = u * u + v * v;
            glm::vec3 n(0, 0, 1);
            if (r2 < 0.64f) {
                n = glm::normalize(glm::vec3(u, v, std::sqrt(0.8f - r2) * 1.5f));
            }
            std::uint8_t* p = &pixels[(std::size_t(y) * size + x) * 3];
            for (int c = 0; c < 3; ++c) {
                p[c] = std::uint8_t(std::lround((n[c] * 0.5f + 0.5f) * 255.0f));
            }
        }
    }
    return encodePng(size, size, 3, pixels);
}

// Grey stripes along u (left to right): `levels` values from `low` to `high`.
std::vector<std::uint8_t> stripesPng(std::uint32_t size, int levels, float low, float high) {
    std::vector<std::uint8_t> pixels(std::size_t(size) * size);
    for (std::uint32_t y = 0; y < size; ++y) {
        for (std::uint32_t x = 0; x < size; ++x) {
            const int level = int(std::uint64_t(x) * std::uint64_t(levels) / size);
            const float value = low + (high - low) * float(level) / float(levels - 1);
            pixels[std::size_t(y) * size + x] = std::uint8_t(std::lround(value * 255.0f));
        }
    }
    return encodePng(size, size, 1, pixels);
}

}  // namespace

std::vector<GeneratedFile> generateTextureTest(std::uint32_t textureSize) {
    const std::string name = kTextureTestName;
    TexturedObj obj;
    obj.line(
        "# shadelab textured material test: base colour, normal, roughness and metalness maps");
    obj.line("mtllib " + name + ".mtl");
    const char* materials[] = {"checker", "bumps", "rough", "metal", "everything"};
    for (int i = 0; i < 5; ++i) {
        obj.line(std::string("o ") + materials[i]);
        obj.line(std::string("usemtl ") + materials[i]);
        obj.sphere(glm::vec3(-6.0f + 3.0f * float(i), 1.2f, 0.0f), 1.2f, 64, 32);
    }
    obj.line("o ground");
    obj.line("usemtl ground");
    obj.plane(glm::vec3(0.0f), 9.0f, 6.0f);

    const std::string mtl =
        "# shadelab textured material test\n"
        "newmtl checker\nKd 1 1 1\nKs 0.04 0.04 0.04\nPr 64\nmap_Kd checker.png\n\n"
        "newmtl bumps\nKd 0.7 0.7 0.7\nKs 0.3 0.3 0.3\nPr 128\nnorm bumps.png\n\n"
        "newmtl rough\nKd 0.6 0.1 0.1\nKs 0.5 0.5 0.5\nPr 256\nmap_Pr rough.png\n\n"
        "newmtl metal\nKd 1.0 0.78 0.34\nKs 1.0 0.78 0.34\nPr 256\nPm 1\nmap_Pm metal.png\n\n"
        "newmtl everything\nKd 1 1 1\nKs 0.5 0.5 0.5\nPr 128\nPm 1\nmap_Kd checker.png\n"
        "norm bumps.png\nmap_Pr rough.png\nmap_Pm metal.png\n\n"
        "newmtl ground\nKd 0.8 0.8 0.8\nKs 0.04 0.04 0.04\nPr 32\nmap_Kd -s 1 1 1 checker.png\n"
        "norm bumps.png\n";
    std::vector<GeneratedFile> files;
    files.push_back(
        {name + ".obj", std::vector<std::uint8_t>(obj.text().begin(), obj.text().end())});
    files.push_back({name + ".mtl", std::vector<std::uint8_t>(mtl.begin(), mtl.end())});
    files.push_back({"checker.png", checkerPng(textureSize)});
    files.push_back({"bumps.png", bumpNormalPng(textureSize)});
    files.push_back({"rough.png", stripesPng(textureSize, 8, 0.1f, 1.0f)});
    files.push_back({"metal.png", stripesPng(textureSize, 2, 0.0f, 1.0f)});
    return files;
}

}  // namespace shadelab
