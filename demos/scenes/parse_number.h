// Strict number parsing for the command lines of fluid-demo and fluid-viewer: the whole text must be
// the number, in range, or the parse fails (the caller names the flag in its message).
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace scenes {

/// A decimal integer in [min, max] into out; false (out unchanged) otherwise.
inline bool parseInt(const std::string& text, long long min, long long max, int& out) {
    if (text.empty()) return false;
    errno = 0;
    char* end = nullptr;
    const long long value = std::strtoll(text.c_str(), &end, 10);
    if (errno != 0 || *end != '\0' || value < min || value > max) return false;
    out = static_cast<int>(value);
    return true;
}

/// A finite number > 0 (also after rounding to float) into out; false (out unchanged) otherwise.
inline bool parsePositive(const std::string& text, float& out) {
    if (text.empty()) return false;
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (errno != 0 || *end != '\0' || !std::isfinite(value) || !(value > 0.0)) return false;
    const float asFloat = static_cast<float>(value);
    if (!(asFloat > 0.0f) || !std::isfinite(asFloat)) return false;
    out = asFloat;
    return true;
}

/// A finite number in [min, max] (also after rounding to float) into out; false (out unchanged) otherwise.
inline bool parseInRange(const std::string& text, double min, double max, float& out) {
    if (text.empty()) return false;
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (errno != 0 || *end != '\0' || !std::isfinite(value) || value < min || value > max) return false;
    out = static_cast<float>(value);
    return true;
}

}  // namespace scenes
