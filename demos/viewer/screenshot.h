// Saving what the renderer has drawn so far (before SDL_RenderPresent) to an image file.
#pragma once

#include <string>

#include <SDL.h>

namespace viewer {

/// Reads the renderer's whole output back (SDL_RenderReadPixels, RGBA) and writes it to path: PNG
/// (stb_image_write) when path ends in ".png", otherwise BMP (SDL_SaveBMP). Call before
/// SDL_RenderPresent. False with a message in error on failure.
bool saveScreenshot(SDL_Renderer* renderer, const std::string& path, std::string& error);

}  // namespace viewer
