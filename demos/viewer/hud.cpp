// The text panel (see hud.h).
#include "hud.h"

#include <cstdio>

#include <fluid/profile.h>

#include "bitmap_font.h"

namespace viewer {
namespace {

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string formatInt(const char* pattern, long long value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

}  // namespace

int hudWidth(int windowWidth) { return windowWidth >= 640 ? 250 : 125; }

void drawHud(SDL_Renderer* renderer, const SDL_Rect& panel, const scenes::Scene& scene, const HudState& state) {
    SDL_SetRenderDrawColor(renderer, 28, 30, 40, 255);
    SDL_RenderFillRect(renderer, &panel);

    const int scale = panel.w >= 200 ? 2 : 1;
    const int x = panel.x + 4 * scale;
    int y = panel.y + 4 * scale;
    const SDL_Color title{255, 220, 120, 255}, text{235, 235, 235, 255}, dim{150, 150, 165, 255},
        alert{255, 90, 80, 255};
    const auto line = [&](const std::string& s, SDL_Color color) {
        if (y + kGlyphHeight * scale > panel.y + panel.h) return;
        drawText(renderer, x, y, s, scale, color);
        y += kLineAdvance * scale;
    };

    const fluid::World& world = scene.world();
    line(scene.name(), title);
    line(formatInt("scene %lld/", state.sceneIndex + 1) + std::to_string(state.sceneCount), dim);
    line(formatInt("particles %lld", world.particleCount()), text);
    line(format("step %.2f ms", state.smoothedMilliseconds), text);
    line(formatInt("threads %lld", state.threads), text);
    line(formatInt("substeps %lld", world.profile().substeps), text);
    line(format("t = %.2f s", world.time()), text);
    line(std::string("color ") + colorModeName(state.color), text);
    line(state.paused ? "paused" : "running", state.paused ? alert : dim);
    y += kLineAdvance * scale / 2;

    line("profile (ms)", title);
    const fluid::StepProfile& profile = world.profile();
    for (int i = 0; i < fluid::kPassCount; ++i) {
        if (profile.passes[i].runs == 0) continue;  // only passes that ran
        char row[64];
        std::snprintf(row, sizeof row, "%-11s%6.2f", fluid::passName(static_cast<fluid::Pass>(i)),
                      profile.passes[i].milliseconds);
        line(row, text);
    }
    y += kLineAdvance * scale / 2;

    for (const char* help : {"space pause  n step", "r reset  t threads", "c color  q quit",
                             "arrows/tab: scene", "mouse l drag r pour"}) {
        line(help, dim);
    }
    if (!state.message.empty()) {
        // Wrapped at the panel's width.
        const int perLine = (panel.w - 8 * scale) / (kGlyphAdvance * scale);
        for (std::size_t k = 0; k < state.message.size() && perLine > 0; k += std::size_t(perLine)) {
            line(state.message.substr(k, std::size_t(perLine)), alert);
        }
    }
}

}  // namespace viewer
