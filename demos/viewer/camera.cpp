// Camera (see camera.h).
#include "camera.h"

#include <algorithm>

namespace viewer {

fluid::Aabb sceneView(const scenes::SceneBounds& bounds, const fluid::Aabb& content) {
    fluid::Aabb view = bounds.tank;
    if (bounds.openTop) view.upper.y += 0.25f * bounds.height();
    const bool hasContent = content.upper.x > content.lower.x || content.upper.y > content.lower.y;
    if (hasContent) {
        view.lower = {std::min(view.lower.x, content.lower.x), std::min(view.lower.y, content.lower.y)};
        view.upper = {std::max(view.upper.x, content.upper.x), std::max(view.upper.y, content.upper.y)};
    }
    const float margin = 0.04f * std::max(view.upper.x - view.lower.x, view.upper.y - view.lower.y);
    view.lower = view.lower - fluid::Vec2{margin, margin};
    view.upper = view.upper + fluid::Vec2{margin, margin};
    return view;
}

void Camera::fit(const fluid::Aabb& view, const SDL_Rect& viewport) {
    viewport_ = viewport;
    const float width = std::max(view.upper.x - view.lower.x, 1e-6f);
    const float height = std::max(view.upper.y - view.lower.y, 1e-6f);
    scale_ = std::min(float(viewport.w) / width, float(viewport.h) / height);
    const float centreX = 0.5f * (view.lower.x + view.upper.x);
    const float centreY = 0.5f * (view.lower.y + view.upper.y);
    originX_ = float(viewport.x) + 0.5f * float(viewport.w) - centreX * scale_;
    originY_ = float(viewport.y) + 0.5f * float(viewport.h) + centreY * scale_;
}

}  // namespace viewer
