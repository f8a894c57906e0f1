// An RGB picture of a rectangle of the world (y up), with the few drawing calls the frames need.
#pragma once

#include <cstdint>
#include <vector>

#include <fluid/math.h>

namespace fluid_demo {

struct Rgb {
    std::uint8_t r, g, b;
};

/// Colour of a particle by speed: blue at rest, white at half of fullScale, red at fullScale and above [m/s].
Rgb speedColor(float speed, float fullScale);

class Canvas {
public:
    /// A picture of `view` about `widthPixels` wide; pixels are square, so the height follows the view.
    Canvas(const fluid::Aabb& view, int widthPixels, Rgb background);

    int width() const { return width_; }
    int height() const { return height_; }
    /// Pixels per metre.
    float scale() const { return scale_; }
    /// Rows of width * 3 bytes, top row first.
    const std::uint8_t* data() const { return pixels_.data(); }

    /// A filled disc at a world point with a radius in pixels (at least one pixel is always set).
    void fillDisc(fluid::Vec2 center, float radiusPixels, Rgb color);
    /// An axis-aligned line segment from a to b (world points), `thickness` pixels wide.
    void drawLine(fluid::Vec2 a, fluid::Vec2 b, int thickness, Rgb color);
    /// A line segment of any direction from a to b (world points), `thickness` pixels wide.
    void drawSegment(fluid::Vec2 a, fluid::Vec2 b, int thickness, Rgb color);

private:
    void set(int x, int y, Rgb color);
    float toPixelX(float x) const { return (x - view_.lower.x) * scale_; }
    float toPixelY(float y) const { return (view_.upper.y - y) * scale_; }

    fluid::Aabb view_;
    int width_ = 0;
    int height_ = 0;
    float scale_ = 1.0f;
    std::vector<std::uint8_t> pixels_;
};

}  // namespace fluid_demo
