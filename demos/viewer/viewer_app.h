// fluid-viewer's window: the frame loop, keyboard and mouse, and what one frame draws.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <SDL.h>

#include "body_drag.h"
#include "camera.h"
#include "hud.h"
#include "scenes/scene.h"
#include "sdl_debug_draw.h"
#include "viewer_options.h"

namespace viewer {

class ViewerApp {
public:
    explicit ViewerApp(const ViewerOptions& options);
    ~ViewerApp();
    ViewerApp(const ViewerApp&) = delete;
    ViewerApp& operator=(const ViewerApp&) = delete;

    /// Opens the window and runs until it is closed (or for options.frames frames); returns the exit
    /// status: 0 ok, 1 SDL, the scene or a step failed, or the screenshot could not be written.
    int run();

private:
    bool openWindow(std::string& error);
    /// Replaces the scene by scene `index` of sceneList() with `threads` threads; on failure keeps the
    /// current one (if any) and returns false with the library's message in error.
    bool loadScene(int index, int threads, std::string& error);
    void layout();
    void handleEvent(const SDL_Event& event);
    void handleKey(const SDL_KeyboardEvent& key);
    /// World point under a mouse position given in window coordinates [m].
    fluid::Vec2 mouseToWorld(int x, int y) const;
    /// Pours and steps (unless paused); false if the step failed.
    bool advance();
    /// Draws one frame; with capture, saves it to options.screenshot before presenting.
    bool render(bool capture);
    void drawTank();

    ViewerOptions options_;
    SDL_Window* window_ = nullptr;
    SDL_Renderer* renderer_ = nullptr;
    std::unique_ptr<SdlFluidDraw> fluidDraw_;
    std::unique_ptr<SdlBox2dDraw> box2dDraw_;
    Camera camera_;
    SDL_Rect panel_{0, 0, 0, 0};

    std::unique_ptr<scenes::Scene> scene_;
    fluid::Aabb view_;            // the box of the world the camera fits [m]
    HudState hud_;
    BodyDrag drag_;
    bool pouring_ = false;
    fluid::Vec2 mouseWorld_;      // world point under the cursor [m]
    bool stepOnce_ = false;
    bool quit_ = false;
    bool smoothedValid_ = false;
    std::vector<float> densities_;       // reused buffers for the colour modes
    std::vector<std::uint32_t> colors_;
};

}  // namespace viewer
