// Screenshots (see screenshot.h).
#include "screenshot.h"

#include <cstdint>
#include <vector>

#include <stb_image_write.h>

namespace viewer {
namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
    return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool saveScreenshot(SDL_Renderer* renderer, const std::string& path, std::string& error) {
    int width = 0, height = 0;
    if (SDL_GetRendererOutputSize(renderer, &width, &height) != 0 || width <= 0 || height <= 0) {
        error = std::string("cannot get the renderer's size: ") + SDL_GetError();
        return false;
    }
    const int pitch = width * 4;
    std::vector<std::uint8_t> pixels(std::size_t(pitch) * std::size_t(height));
    // RGBA32 is R, G, B, A in memory order on any byte order, which is what stb expects.
    if (SDL_RenderReadPixels(renderer, nullptr, SDL_PIXELFORMAT_RGBA32, pixels.data(), pitch) != 0) {
        error = std::string("cannot read the frame back: ") + SDL_GetError();
        return false;
    }
    for (std::size_t k = 3; k < pixels.size(); k += 4) pixels[k] = 255;  // the window has no alpha

    if (endsWith(path, ".png") || endsWith(path, ".PNG")) {
        if (!stbi_write_png(path.c_str(), width, height, 4, pixels.data(), pitch)) {
            error = "cannot write " + path;
            return false;
        }
        return true;
    }
    SDL_Surface* surface = SDL_CreateRGBSurfaceWithFormatFrom(pixels.data(), width, height, 32, pitch,
                                                              SDL_PIXELFORMAT_RGBA32);
    if (!surface) {
        error = std::string("cannot wrap the frame: ") + SDL_GetError();
        return false;
    }
    const bool saved = SDL_SaveBMP(surface, path.c_str()) == 0;
    if (!saved) error = "cannot write " + path + ": " + SDL_GetError();
    SDL_FreeSurface(surface);
    return saved;
}

}  // namespace viewer
