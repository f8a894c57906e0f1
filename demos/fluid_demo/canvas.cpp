// An RGB picture of a rectangle of the world with discs and lines (see canvas.h).
#include "canvas.h"

#include <algorithm>
#include <cmath>

namespace fluid_demo {

Rgb speedColor(float speed, float fullScale) {
    const Rgb slow{40, 90, 255}, middle{255, 255, 255}, fast{255, 40, 30};
    float u = std::isfinite(speed) ? std::clamp(speed / fullScale, 0.0f, 1.0f) : 1.0f;
    auto mix = [](Rgb a, Rgb b, float w) {
        auto channel = [w](std::uint8_t x, std::uint8_t y) {
            return static_cast<std::uint8_t>(std::lround(x + w * (float(y) - float(x))));
        };
        return Rgb{channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
    };
    return u < 0.5f ? mix(slow, middle, 2.0f * u) : mix(middle, fast, 2.0f * u - 1.0f);
}

Canvas::Canvas(const fluid::Aabb& view, int widthPixels, Rgb background) : view_(view) {
    const float viewWidth = std::max(1e-6f, view.upper.x - view.lower.x);
    const float viewHeight = std::max(1e-6f, view.upper.y - view.lower.y);
    width_ = std::max(1, widthPixels);
    scale_ = float(width_) / viewWidth;
    height_ = std::max(1, static_cast<int>(std::lround(viewHeight * scale_)));
    pixels_.resize(std::size_t(width_) * std::size_t(height_) * 3);
    for (std::size_t i = 0; i < pixels_.size(); i += 3) {
        pixels_[i] = background.r;
        pixels_[i + 1] = background.g;
        pixels_[i + 2] = background.b;
    }
}

void Canvas::set(int x, int y, Rgb color) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    std::uint8_t* p = &pixels_[(std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 3];
    p[0] = color.r;
    p[1] = color.g;
    p[2] = color.b;
}

void Canvas::fillDisc(fluid::Vec2 center, float radiusPixels, Rgb color) {
    if (!fluid::isFinite(center)) return;
    const float cx = toPixelX(center.x);
    const float cy = toPixelY(center.y);
    if (cx < -radiusPixels - 1 || cy < -radiusPixels - 1 || cx > width_ + radiusPixels + 1 ||
        cy > height_ + radiusPixels + 1)
        return;
    set(static_cast<int>(std::floor(cx)), static_cast<int>(std::floor(cy)), color);
    const int x0 = static_cast<int>(std::floor(cx - radiusPixels));
    const int x1 = static_cast<int>(std::ceil(cx + radiusPixels));
    const int y0 = static_cast<int>(std::floor(cy - radiusPixels));
    const int y1 = static_cast<int>(std::ceil(cy + radiusPixels));
    const float r2 = radiusPixels * radiusPixels;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const float dx = float(x) + 0.5f - cx;
            const float dy = float(y) + 0.5f - cy;
            if (dx * dx + dy * dy <= r2) set(x, y, color);
        }
    }
}

void Canvas::drawLine(fluid::Vec2 a, fluid::Vec2 b, int thickness, Rgb color) {
    const int ax = static_cast<int>(std::floor(toPixelX(a.x))), ay = static_cast<int>(std::floor(toPixelY(a.y)));
    const int bx = static_cast<int>(std::floor(toPixelX(b.x))), by = static_cast<int>(std::floor(toPixelY(b.y)));
    const int half = thickness / 2;
    const int xLow = std::min(ax, bx) - half, xHigh = std::max(ax, bx) - half + thickness - 1;
    const int yLow = std::min(ay, by) - half, yHigh = std::max(ay, by) - half + thickness - 1;
    for (int y = yLow; y <= yHigh; ++y)
        for (int x = xLow; x <= xHigh; ++x) set(x, y, color);
}

void Canvas::drawSegment(fluid::Vec2 a, fluid::Vec2 b, int thickness, Rgb color) {
    if (!fluid::isFinite(a) || !fluid::isFinite(b)) return;
    const float ax = toPixelX(a.x), ay = toPixelY(a.y), bx = toPixelX(b.x), by = toPixelY(b.y);
    // Skip segments far outside the picture (a wall body reaching beyond the view is clipped per pixel).
    const float reach = float(width_ + height_);
    if (std::max(ax, bx) < -reach || std::min(ax, bx) > reach + width_ || std::max(ay, by) < -reach ||
        std::min(ay, by) > reach + height_)
        return;
    // A square brush stamped every half pixel along the segment.
    const float length = std::hypot(bx - ax, by - ay);
    const int stamps = std::max(1, static_cast<int>(std::ceil(2.0f * length)));
    const int half = thickness / 2;
    for (int k = 0; k <= stamps; ++k) {
        const float t = float(k) / float(stamps);
        const int x = static_cast<int>(std::floor(ax + t * (bx - ax))) - half;
        const int y = static_cast<int>(std::floor(ay + t * (by - ay))) - half;
        for (int dy = 0; dy < thickness; ++dy)
            for (int dx = 0; dx < thickness; ++dx) set(x + dx, y + dy, color);
    }
}

}  // namespace fluid_demo
