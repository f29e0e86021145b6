#include "app/screenshot.hpp"

#include <chrono>
#include <ctime>

#include "io/image_files.hpp"

namespace shadelab {

namespace {

std::string timestampedName() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const auto millis =
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() %
        1000;
    std::tm local{};
#if defined(_WIN32)
    localtime_s(&local, &seconds);  // the C runtime's thread-safe form, arguments swapped
#else
    localtime_r(&seconds, &local);
#endif
    char name[64];
    std::strftime(name, sizeof(name), "shadelab-%Y%m%d-%H%M%S", &local);
    return std::string(name) + "-" + std::to_string(1000 + millis).substr(1);
}

}  // namespace

void ScreenshotCapture::record(VkCommandBuffer commands, const OutputTarget& target,
                               VkFormat format, const Renderer* linear) {
    // More drawing (the UI, the present transition) follows in the same frame.
    capture_.record(commands, target, format, linear, true);
}

std::vector<std::string> ScreenshotCapture::write(const std::filesystem::path& directory) {
    const FrameImages images = capture_.read();
    const std::string name = timestampedName();
    std::vector<std::string> paths;
    const std::filesystem::path png = directory / (name + ".png");
    writePng(png, images.width, images.height, images.display);
    paths.push_back(png.string());
    if (!images.linear.empty()) {
        const std::filesystem::path pfm = directory / (name + ".pfm");
        writePfm(pfm, images.width, images.height, images.linear);
        paths.push_back(pfm.string());
    }
    return paths;
}

}  // namespace shadelab
