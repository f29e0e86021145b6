#include "scene/scene_textures.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "io/image_decode.hpp"
#include "scene/bump_maps.hpp"

namespace shadelab {

namespace {

// Decodes one image; false with `problem` set when it is unusable.
bool decodeOne(const ImageSource& source, TextureImage& image, std::string& problem) {
    if (source.file.empty()) {
        return decodeImage(source.bytes, image, problem);
    }
    std::vector<std::uint8_t> encoded;
    if (!readFileRange(source.file, source.offset, source.length, encoded, problem)) {
        return false;
    }
    return decodeImage(encoded, image, problem);
}

// "material 'a'", "materials 'a', 'b' and 3 more".
std::string materialList(const std::vector<std::string>& names) {
    std::string text = names.size() == 1 ? "material " : "materials ";
    const std::size_t shown = std::min<std::size_t>(names.size(), 3);
    for (std::size_t i = 0; i < shown; ++i) {
        text += (i > 0 ? ", '" : "'") + names[i] + "'";
    }
    if (names.size() > shown) {
        text += " and " + std::to_string(names.size() - shown) + " more";
    }
    return text;
}

}  // namespace

void decodeSceneTextures(Scene& scene) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t imageCount = scene.images.size();
    scene.imageSources.resize(imageCount);

    // Which images are used, and by which materials (for the warnings).
    std::vector<std::vector<std::string>> users(imageCount);
    for (const Material& material : scene.materials) {
        for (const TextureSlot* slot : textureSlots(material)) {
            if (!slot->present() || std::size_t(slot->texture) >= scene.textures.size()) {
                continue;
            }
            const std::uint32_t image = scene.textures[std::size_t(slot->texture)].image;
            if (image < imageCount && std::find(users[image].begin(), users[image].end(),
                                                material.name) == users[image].end()) {
                users[image].push_back(material.name);
            }
        }
    }

    std::vector<std::string> problems(imageCount);
    std::vector<char> usable(imageCount, 0);
    std::vector<std::size_t> work;
    for (std::size_t i = 0; i < imageCount; ++i) {
        if (!users[i].empty()) {
            work.push_back(i);
        }
    }
    // One task per image, largest first would be better balanced but needs the sizes: the
    // images are independent, so a shared counter hands them out.
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
        for (std::size_t k = next++; k < work.size(); k = next++) {
            const std::size_t i = work[k];
            TextureImage& image = scene.images[i];
            image.pixels.clear();
            const ImageSource& source = scene.imageSources[i];
            usable[i] = decodeOne(source, image, problems[i]) ? 1 : 0;
            if (usable[i] && source.bumpMap && !looksLikeNormalMap(image)) {
                heightToNormalMap(image, source.bumpScale);
            }
        }
    };
    const std::size_t threadCount =
        std::min<std::size_t>(work.size(), std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> threads;
    for (std::size_t t = 1; t < threadCount; ++t) {
        threads.emplace_back(worker);
    }
    worker();
    for (std::thread& thread : threads) {
        thread.join();
    }

    for (std::size_t i : work) {
        if (!usable[i]) {
            scene.warnings.push_back(scene.images[i].source + ": texture " + problems[i] + "; " +
                                     materialList(users[i]) + " use" +
                                     (users[i].size() == 1 ? "s" : "") + " the factor instead");
        }
    }

    // Renumber: keep usable images and the textures that sample them.
    std::vector<std::int64_t> imageIndex(imageCount, -1);
    std::vector<TextureImage> images;
    std::vector<ImageSource> sources;
    for (std::size_t i = 0; i < imageCount; ++i) {
        if (usable[i]) {
            imageIndex[i] = std::int64_t(images.size());
            images.push_back(std::move(scene.images[i]));
            sources.push_back(std::move(scene.imageSources[i]));
        }
    }
    std::vector<std::int32_t> textureIndex(scene.textures.size(), -1);
    std::vector<Texture> textures;
    for (std::size_t t = 0; t < scene.textures.size(); ++t) {
        Texture texture = scene.textures[t];
        if (texture.image < imageCount && imageIndex[texture.image] >= 0) {
            texture.image = std::uint32_t(imageIndex[texture.image]);
            textureIndex[t] = std::int32_t(textures.size());
            textures.push_back(texture);
        }
    }
    for (Material& material : scene.materials) {
        for (TextureSlot* slot : textureSlots(material)) {
            if (slot->present()) {
                slot->texture = std::size_t(slot->texture) < textureIndex.size()
                                    ? textureIndex[std::size_t(slot->texture)]
                                    : -1;
            }
        }
    }
    scene.images = std::move(images);
    scene.imageSources = std::move(sources);
    scene.textures = std::move(textures);
    scene.load.textureMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace shadelab
