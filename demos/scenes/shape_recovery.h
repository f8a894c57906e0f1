// Shape recovery of a spring-held object (issue 4, elastic objects): the RMS distance of its particles
// from their rest configuration after removing the centre-of-mass translation and the best-fit rotation
// (2D Procrustes), the measure of `jelly_drop` and of the tests.
#pragma once

#include <vector>

#include <fluid/world.h>

namespace scenes {

/// RMS over i of |(p_i - p_c) - R(theta) (r_i - r_c)| for rest points r and current points p of equal
/// count (r_c, p_c their centroids: equal masses), at the angle that minimises it,
/// theta = atan2(sum cross(a_i, b_i), sum dot(a_i, b_i)) with a = r - r_c, b = p - p_c [units of the
/// points]. Writes theta [rad] to *angle when given. NaN when empty, of different counts, or not finite.
double procrustesRmsDistance(const std::vector<fluid::Vec2>& rest, const std::vector<fluid::Vec2>& current,
                             double* angle = nullptr);

/// Measures objects of a world against World::objectRestShape, reusing its buffers between calls.
class ShapeRecovery {
public:
    /// procrustesRmsDistance of the object's particles that still exist [m]; NaN if the world does not
    /// know the object or it has no particle left.
    double rmsDistance(const fluid::World& world, fluid::ObjectId object);

private:
    std::vector<fluid::ParticleId> ids_;
    std::vector<fluid::Vec2> restAll_;
    std::vector<fluid::Vec2> rest_;
    std::vector<fluid::Vec2> current_;
};

}  // namespace scenes
