// Shape recovery of a spring-held object (see shape_recovery.h): 2D Procrustes in closed form.
#include "scenes/shape_recovery.h"

#include <cmath>
#include <limits>

namespace scenes {

double procrustesRmsDistance(const std::vector<fluid::Vec2>& rest, const std::vector<fluid::Vec2>& current,
                             double* angle) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (angle) *angle = nan;
    const std::size_t n = rest.size();
    if (n == 0 || current.size() != n) return nan;
    double rx = 0.0, ry = 0.0, px = 0.0, py = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        rx += rest[i].x, ry += rest[i].y;
        px += current[i].x, py += current[i].y;
    }
    rx /= double(n), ry /= double(n), px /= double(n), py /= double(n);
    // The squared residual sum |b - R a|^2 = sum |a|^2 + |b|^2 - 2 (cos theta D + sin theta C) with
    // D = sum a.b and C = sum a x b is smallest at theta = atan2(C, D).
    double dotSum = 0.0, crossSum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double ax = rest[i].x - rx, ay = rest[i].y - ry;
        const double bx = current[i].x - px, by = current[i].y - py;
        dotSum += ax * bx + ay * by;
        crossSum += ax * by - ay * bx;
    }
    const double theta = std::atan2(crossSum, dotSum);
    const double c = std::cos(theta), s = std::sin(theta);
    // The residual summed directly (not from the expanded form, which cancels badly when it is small).
    double squared = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double ax = rest[i].x - rx, ay = rest[i].y - ry;
        const double dx = (current[i].x - px) - (c * ax - s * ay);
        const double dy = (current[i].y - py) - (s * ax + c * ay);
        squared += dx * dx + dy * dy;
    }
    const double rms = std::sqrt(squared / double(n));
    if (!std::isfinite(rms)) return nan;
    if (angle) *angle = theta;
    return rms;
}

double ShapeRecovery::rmsDistance(const fluid::World& world, fluid::ObjectId object) {
    ids_.clear();
    restAll_.clear();
    if (!world.objectRestShape(object, ids_, restAll_) || ids_.size() != restAll_.size())
        return std::numeric_limits<double>::quiet_NaN();
    rest_.clear();
    current_.clear();
    const fluid::Vec2* x = world.positions();
    for (std::size_t k = 0; k < ids_.size(); ++k) {
        const int index = world.indexOf(ids_[k]);
        if (index < 0) continue;
        rest_.push_back(restAll_[k]);
        current_.push_back(x[index]);
    }
    return procrustesRmsDistance(rest_, current_);
}

}  // namespace scenes
