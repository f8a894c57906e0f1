// The text panel at the left of the window: scene, particle count, step time, threads, the per-pass
// profile of the last step and the keys.
#pragma once

#include <string>

#include <SDL.h>

#include "particle_colors.h"
#include "scenes/scene.h"

namespace viewer {

/// What the panel shows besides the scene itself.
struct HudState {
    int sceneIndex = 0;             ///< position in scenes::sceneList()
    int sceneCount = 0;
    double smoothedMilliseconds = 0.0;  ///< Scene::lastStepMilliseconds, smoothed [ms]
    int threads = 1;
    ColorMode color = ColorMode::speed;
    bool paused = false;
    std::string message;            ///< last error or notice; empty = none
};

/// Width of the panel for a window of that width [pixels] (19 characters at the font scale it picks).
int hudWidth(int windowWidth);

/// Draws the panel into panel (its background too).
void drawHud(SDL_Renderer* renderer, const SDL_Rect& panel, const scenes::Scene& scene, const HudState& state);

}  // namespace viewer
