// fluid-viewer's window (see viewer_app.h).
#include "viewer_app.h"

#include <algorithm>
#include <cstdio>

#include <box2d/box2d.h>

#include "fluid_pour.h"
#include "particle_colors.h"
#include "scenes/scene_registry.h"
#include "screenshot.h"
#include "viewer_palette.h"

namespace viewer {
namespace {

constexpr Uint32 kFrameMilliseconds = 16;  // about 60 frames per second when running interactively
constexpr double kSmoothing = 0.1;         // weight of the newest step time in the running average

int sceneIndexOf(const std::string& name) {
    const std::vector<scenes::SceneInfo>& list = scenes::sceneList();
    for (std::size_t k = 0; k < list.size(); ++k) {
        if (name == list[k].name) return static_cast<int>(k);
    }
    return -1;
}

}  // namespace

ViewerApp::ViewerApp(const ViewerOptions& options) : options_(options) {
    hud_.color = options.color;
    hud_.threads = options.sceneOptions.threads;
    hud_.sceneCount = static_cast<int>(scenes::sceneList().size());
}

ViewerApp::~ViewerApp() {
    drag_.end();  // before the scene's b2World goes
    scene_.reset();
    fluidDraw_.reset();
    box2dDraw_.reset();
    if (renderer_) SDL_DestroyRenderer(renderer_);
    if (window_) SDL_DestroyWindow(window_);
    SDL_Quit();
}

bool ViewerApp::openWindow(std::string& error) {
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
        error = std::string("cannot initialise SDL video: ") + SDL_GetError();
        return false;
    }
    window_ = SDL_CreateWindow("fluid-viewer", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, options_.windowWidth,
                               options_.windowHeight, SDL_WINDOW_SHOWN | SDL_WINDOW_RESIZABLE);
    if (!window_) {
        error = std::string("cannot open a window: ") + SDL_GetError();
        return false;
    }
    if (!options_.software) renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_ACCELERATED);
    if (!renderer_) {
        // No accelerated renderer (e.g. under Xvfb without GL): SDL's software renderer draws the same.
        SDL_SetHint(SDL_HINT_RENDER_DRIVER, "software");
        renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
    }
    if (!renderer_) {
        error = std::string("cannot create a renderer: ") + SDL_GetError();
        return false;
    }
    SDL_RendererInfo info;
    if (SDL_GetRendererInfo(renderer_, &info) == 0) std::fprintf(stderr, "fluid-viewer: renderer %s\n", info.name);
    fluidDraw_ = std::make_unique<SdlFluidDraw>(renderer_, camera_);
    box2dDraw_ = std::make_unique<SdlBox2dDraw>(renderer_, camera_);
    return true;
}

bool ViewerApp::loadScene(int index, int threads, std::string& error) {
    const std::vector<scenes::SceneInfo>& list = scenes::sceneList();
    if (index < 0 || index >= static_cast<int>(list.size())) {
        error = "no scene at index " + std::to_string(index);
        return false;
    }
    drag_.end();  // the joint belongs to the current scene's b2World
    pouring_ = false;
    scenes::SceneOptions sceneOptions = options_.sceneOptions;
    sceneOptions.threads = threads;
    fluid::Result<std::unique_ptr<scenes::Scene>> created = scenes::createScene(list[index].name, sceneOptions);
    if (!created) {
        error = std::string("cannot create ") + list[index].name + ": " + created.status.message();
        return false;
    }
    scene_ = std::move(created.value);
    hud_.sceneIndex = index;
    hud_.threads = threads;
    hud_.smoothedMilliseconds = 0.0;
    hud_.message.clear();
    smoothedValid_ = false;
    view_ = sceneView(scene_->bounds(), scene_->world().bounds());
    layout();
    return true;
}

void ViewerApp::layout() {
    int width = options_.windowWidth, height = options_.windowHeight;
    SDL_GetRendererOutputSize(renderer_, &width, &height);
    const int panelWidth = hudWidth(width);
    panel_ = {0, 0, panelWidth, height};
    const SDL_Rect viewport{panelWidth, 0, std::max(1, width - panelWidth), height};
    camera_.fit(view_, viewport);
}

fluid::Vec2 ViewerApp::mouseToWorld(int x, int y) const {
    // Window coordinates differ from the renderer's pixels on a high-DPI display.
    int windowWidth = 1, windowHeight = 1, outputWidth = 1, outputHeight = 1;
    SDL_GetWindowSize(window_, &windowWidth, &windowHeight);
    SDL_GetRendererOutputSize(renderer_, &outputWidth, &outputHeight);
    const float sx = windowWidth > 0 ? float(outputWidth) / float(windowWidth) : 1.0f;
    const float sy = windowHeight > 0 ? float(outputHeight) / float(windowHeight) : 1.0f;
    return camera_.toWorld(float(x) * sx, float(y) * sy);
}

void ViewerApp::handleKey(const SDL_KeyboardEvent& key) {
    const SDL_Keycode code = key.keysym.sym;
    if (key.repeat && code != SDLK_n) return;
    std::string error;
    const int count = hud_.sceneCount;
    switch (code) {
        case SDLK_ESCAPE:
        case SDLK_q: quit_ = true; break;
        case SDLK_SPACE: hud_.paused = !hud_.paused; break;
        case SDLK_n:
            if (hud_.paused) stepOnce_ = true;
            break;
        case SDLK_r:
            if (!loadScene(hud_.sceneIndex, hud_.threads, error)) hud_.message = error;
            break;
        case SDLK_RIGHT:
        case SDLK_LEFT:
        case SDLK_TAB: {
            const bool previous = code == SDLK_LEFT || (code == SDLK_TAB && (key.keysym.mod & KMOD_SHIFT));
            const int next = (hud_.sceneIndex + (previous ? count - 1 : 1)) % count;
            if (!loadScene(next, hud_.threads, error)) hud_.message = error;
            break;
        }
        case SDLK_t:
            if (!loadScene(hud_.sceneIndex, hud_.threads == 1 ? 2 : 1, error)) hud_.message = error;
            break;
        case SDLK_c: hud_.color = nextColorMode(hud_.color); break;
        default: break;
    }
    if (!error.empty()) std::fprintf(stderr, "fluid-viewer: %s\n", error.c_str());
}

void ViewerApp::handleEvent(const SDL_Event& event) {
    switch (event.type) {
        case SDL_QUIT: quit_ = true; break;
        case SDL_KEYDOWN: handleKey(event.key); break;
        case SDL_WINDOWEVENT:
            if (event.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) layout();
            break;
        case SDL_MOUSEBUTTONDOWN:
            mouseWorld_ = mouseToWorld(event.button.x, event.button.y);
            if (event.button.button == SDL_BUTTON_LEFT) {
                // Ignored in a fluid-only scene: box2dWorld() is null and begin() returns false.
                drag_.begin(scene_->box2dWorld(), b2Vec2(mouseWorld_.x, mouseWorld_.y));
            } else if (event.button.button == SDL_BUTTON_RIGHT) {
                pouring_ = true;
            }
            break;
        case SDL_MOUSEBUTTONUP:
            if (event.button.button == SDL_BUTTON_LEFT) drag_.end();
            if (event.button.button == SDL_BUTTON_RIGHT) pouring_ = false;
            break;
        case SDL_MOUSEMOTION:
            mouseWorld_ = mouseToWorld(event.motion.x, event.motion.y);
            drag_.moveTo(b2Vec2(mouseWorld_.x, mouseWorld_.y));
            break;
        default: break;
    }
}

bool ViewerApp::advance() {
    if (hud_.paused && !stepOnce_) return true;
    stepOnce_ = false;
    if (pouring_) pourFluid(*scene_, mouseWorld_);
    const fluid::Status status = scene_->step();
    if (!status) {
        hud_.message = "step failed: " + status.message();
        hud_.paused = true;
        std::fprintf(stderr, "fluid-viewer: %s\n", hud_.message.c_str());
        return false;
    }
    const double ms = scene_->lastStepMilliseconds();
    hud_.smoothedMilliseconds = smoothedValid_ ? (1.0 - kSmoothing) * hud_.smoothedMilliseconds + kSmoothing * ms : ms;
    smoothedValid_ = true;
    return true;
}

void ViewerApp::drawTank() {
    // Walls just outside the tank's inner faces, so they never hide a particle at the wall.
    const scenes::SceneBounds& bounds = scene_->bounds();
    const SDL_FPoint lower = camera_.toPixels(bounds.tank.lower);
    const SDL_FPoint upper = camera_.toPixels(bounds.tank.upper);
    const float t = 3.0f;  // [pixels]
    const float left = lower.x, right = upper.x, top = upper.y, bottom = lower.y;
    SDL_FRect walls[4] = {
        {left - t, top, t, bottom - top + t},           // left
        {right, top, t, bottom - top + t},              // right
        {left - t, bottom, right - left + 2.0f * t, t}, // floor
        {left - t, top - t, right - left + 2.0f * t, t} // lid
    };
    SDL_SetRenderDrawColor(renderer_, kTankWallColor.r, kTankWallColor.g, kTankWallColor.b, 255);
    SDL_RenderFillRectsF(renderer_, walls, bounds.openTop ? 3 : 4);
}

bool ViewerApp::render(bool capture) {
    SDL_SetRenderDrawBlendMode(renderer_, SDL_BLENDMODE_NONE);
    SDL_SetRenderDrawColor(renderer_, kBackgroundColor.r, kBackgroundColor.g, kBackgroundColor.b, 255);
    SDL_RenderClear(renderer_);

    const fluid::World& world = scene_->world();
    computeParticleColors(world, hud_.color, densities_, colors_);
    if (!colors_.empty()) fluidDraw_->overrideColors(colors_.data(), static_cast<int>(colors_.size()));
    // Springs first, then the particles a little smaller than usual, so the mesh shows between them.
    const bool springs = world.springCount() > 0;
    world.debugDraw(*fluidDraw_, fluid::kDrawContainer | fluid::kDrawSprings);
    fluidDraw_->setParticleScale(springs ? 0.7f : 1.3f);
    world.debugDraw(*fluidDraw_, fluid::kDrawParticles);
    drawTank();
    if (b2World* bodies = scene_->box2dWorld()) box2dDraw_->drawFixtures(*bodies);
    drawHud(renderer_, panel_, *scene_, hud_);

    bool ok = true;
    if (capture) {
        std::string error;
        ok = saveScreenshot(renderer_, options_.screenshot, error);
        if (ok) {
            std::fprintf(stderr, "fluid-viewer: saved %s\n", options_.screenshot.c_str());
        } else {
            std::fprintf(stderr, "fluid-viewer: %s\n", error.c_str());
        }
    }
    SDL_RenderPresent(renderer_);
    return ok;
}

int ViewerApp::run() {
    std::string error;
    if (!openWindow(error)) {
        std::fprintf(stderr, "fluid-viewer: %s\n", error.c_str());
        return 1;
    }
    if (!loadScene(sceneIndexOf(options_.scene), options_.sceneOptions.threads, error)) {
        std::fprintf(stderr, "fluid-viewer: %s\n", error.c_str());
        return 1;
    }
    std::fprintf(stderr, "fluid-viewer: scene %s, %d particles\n", scene_->name(), scene_->world().particleCount());

    for (char key : options_.press) {
        SDL_Event event{};
        event.type = SDL_KEYDOWN;
        event.key.keysym.sym = key == '<' ? SDLK_LEFT : key == '>' ? SDLK_RIGHT : SDL_Keycode(key);
        SDL_PushEvent(&event);  // handled with the first frame's events, in order
    }

    bool failed = false;
    bool captured = false;
    for (int frame = 1; !quit_; ++frame) {
        const Uint64 start = SDL_GetTicks64();
        SDL_Event event;
        while (SDL_PollEvent(&event)) handleEvent(event);
        if (quit_) break;
        if (!advance()) failed = true;
        const bool last = options_.frames > 0 && frame >= options_.frames;
        const bool capture = last && !options_.screenshot.empty();
        if (!render(capture)) failed = true;
        captured = captured || capture;
        if (last) break;
        if (options_.frames == 0) {
            const Uint64 elapsed = SDL_GetTicks64() - start;
            if (elapsed < kFrameMilliseconds) SDL_Delay(static_cast<Uint32>(kFrameMilliseconds - elapsed));
        }
    }
    // Closed before the last frame (or run without --frames): save the frame as it is now.
    if (!options_.screenshot.empty() && !captured && !render(true)) failed = true;
    return failed ? 1 : 0;
}

}  // namespace viewer
