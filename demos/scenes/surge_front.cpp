// The dam-break surge front and its comparison with an experiment (see surge_front.h).
#include "scenes/surge_front.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scenes {

double measureFrontPosition(const fluid::World& world, float leftWallX, float floorY) {
    const float s = world.spacing();
    const float band = floorY + 2.0f * s;
    const fluid::Vec2* x = world.positions();
    const int n = world.particleCount();
    double front = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
        if (x[i].y < band && std::isfinite(x[i].x)) front = std::max(front, double(x[i].x));
    }
    if (!std::isfinite(front)) return std::numeric_limits<double>::quiet_NaN();
    return front + 0.5 * s - leftWallX;
}

double interpolateSeries(const std::vector<double>& t, const std::vector<double>& z, double at) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (t.empty() || t.size() != z.size() || at < t.front() || at > t.back()) return nan;
    const auto upper = std::lower_bound(t.begin(), t.end(), at);
    const std::size_t j = static_cast<std::size_t>(upper - t.begin());
    if (j == 0 || t[j] == at) return z[j];
    const double w = (at - t[j - 1]) / (t[j] - t[j - 1]);
    return z[j - 1] + w * (z[j] - z[j - 1]);
}

FrontComparison compareFront(const std::vector<double>& T, const std::vector<double>& Z,
                             const FrontSample* table, int tableCount, double maxT) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    FrontComparison result;
    double sumSquared = 0.0;
    double max = 0.0;
    for (int k = 0; k < tableCount; ++k) {
        if (table[k].T <= 0.0 || table[k].T > maxT) continue;
        FrontDeviation point;
        point.T = table[k].T;
        point.zExperiment = table[k].Z;
        point.zSimulated = interpolateSeries(T, Z, table[k].T);
        point.relativeDeviation = std::isfinite(point.zSimulated)
                                      ? std::fabs(point.zSimulated - point.zExperiment) / point.zExperiment
                                      : nan;
        if (std::isfinite(point.relativeDeviation)) {
            sumSquared += point.relativeDeviation * point.relativeDeviation;
            max = std::max(max, point.relativeDeviation);
            ++result.pointsReached;
        }
        result.points.push_back(point);
    }
    result.maxRelativeDeviation = result.pointsReached ? max : nan;
    result.rmsRelativeDeviation = result.pointsReached ? std::sqrt(sumSquared / result.pointsReached) : nan;
    return result;
}

}  // namespace scenes
