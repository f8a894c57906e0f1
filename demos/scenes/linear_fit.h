// Ordinary least-squares line y = intercept + slope x, with its coefficient of determination R^2.
#pragma once

#include <vector>

namespace scenes {

struct LinearFit {
    double slope = 0.0;
    double intercept = 0.0;
    double r2 = 0.0;  ///< 1 - SS_res / SS_tot; NaN with fewer than 2 distinct x or when y is constant
    int points = 0;
};

/// Fits y against x (same length). NaN figures with fewer than two points or all x equal.
LinearFit fitLine(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace scenes
