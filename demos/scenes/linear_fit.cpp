// Ordinary least-squares line fit (see linear_fit.h).
#include "scenes/linear_fit.h"

#include <cmath>
#include <limits>

namespace scenes {

LinearFit fitLine(const std::vector<double>& x, const std::vector<double>& y) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    LinearFit fit;
    fit.points = static_cast<int>(x.size());
    if (x.size() != y.size() || x.size() < 2) {
        fit.slope = fit.intercept = fit.r2 = nan;
        return fit;
    }
    const double n = double(x.size());
    double meanX = 0.0, meanY = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        meanX += x[i];
        meanY += y[i];
    }
    meanX /= n;
    meanY /= n;
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxx += (x[i] - meanX) * (x[i] - meanX);
        sxy += (x[i] - meanX) * (y[i] - meanY);
        syy += (y[i] - meanY) * (y[i] - meanY);
    }
    if (!(sxx > 0.0)) {
        fit.slope = fit.intercept = fit.r2 = nan;
        return fit;
    }
    fit.slope = sxy / sxx;
    fit.intercept = meanY - fit.slope * meanX;
    double ssRes = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double r = y[i] - (fit.intercept + fit.slope * x[i]);
        ssRes += r * r;
    }
    fit.r2 = syy > 0.0 ? 1.0 - ssRes / syy : nan;  // R^2 is undefined when y does not vary
    return fit;
}

}  // namespace scenes
