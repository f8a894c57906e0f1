// Plastic rest-length update of Clavet et al. 2005 §5.2, Algorithm 4, as a pure function so tests can
// check it against hand-worked cases.
#pragma once

namespace fluid {

/// Yield and plasticity of a spring, separately in stretch and compression.
struct Plasticity {
    float yieldStretch = 0.0f;       ///< gamma [-]
    float rateStretch = 0.0f;        ///< alpha [1/s]
    float yieldCompression = 0.0f;   ///< gamma in compression [-]
    float rateCompression = 0.0f;    ///< alpha in compression [1/s]
};

/// Algorithm 4: with tolerable deformation d = gamma L, a spring stretched to r > L + d lengthens its
/// rest length by dt alpha (r - L - d); compressed to r < L - d it shortens it by dt alpha (L - d - r).
inline float updateRestLength(float rest, float length, const Plasticity& p, float dt) {
    const float stretchLimit = rest * (1.0f + p.yieldStretch);
    const float compressLimit = rest * (1.0f - p.yieldCompression);
    if (length > stretchLimit) return rest + dt * p.rateStretch * (length - stretchLimit);
    if (length < compressLimit) return rest - dt * p.rateCompression * (compressLimit - length);
    return rest;
}

}  // namespace fluid
