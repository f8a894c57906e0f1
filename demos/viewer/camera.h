// World metres <-> window pixels: a box of the world fitted, with square pixels and y up, into a
// rectangle of the window.
#pragma once

#include <SDL.h>

#include <fluid/math.h>

#include "scenes/scene_bounds.h"

namespace viewer {

/// The box of the world to show for a scene: its tank (for an open top, a quarter of the tank's height
/// above it too) grown to hold `content` (e.g. the particles' bounds at creation), plus a margin of 4%.
fluid::Aabb sceneView(const scenes::SceneBounds& bounds, const fluid::Aabb& content);

class Camera {
public:
    /// Shows `view` [m] as large as fits into `viewport` [pixels], centred.
    void fit(const fluid::Aabb& view, const SDL_Rect& viewport);

    /// Window position of a world point [pixels].
    SDL_FPoint toPixels(fluid::Vec2 world) const {
        return {originX_ + world.x * scale_, originY_ - world.y * scale_};
    }
    /// World point under a window position [m].
    fluid::Vec2 toWorld(float pixelX, float pixelY) const {
        return {(pixelX - originX_) / scale_, (originY_ - pixelY) / scale_};
    }
    /// Pixels per metre.
    float scale() const { return scale_; }
    /// The window rectangle the camera draws into.
    const SDL_Rect& viewport() const { return viewport_; }

private:
    float scale_ = 1.0f;
    float originX_ = 0.0f;  // window position of world (0, 0) [pixels]
    float originY_ = 0.0f;
    SDL_Rect viewport_{0, 0, 1, 1};
};

}  // namespace viewer
