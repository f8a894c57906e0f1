// Lattice pieces of a fixture's area; see solid_pieces.h.
#include "solid_pieces.h"

#include <algorithm>
#include <cmath>

namespace coupling {

float appendSolidPieces(const b2Shape& shape, const b2Transform& pose, float step, std::vector<b2Vec2>& centres) {
    const b2Shape::Type type = shape.GetType();
    if (type != b2Shape::e_circle && type != b2Shape::e_polygon) return 0.0f;
    if (!(step > 0.0f)) return 0.0f;
    b2MassData unit;
    shape.ComputeMass(&unit, 1.0f);  // at density 1 the mass is the area, the centre the centroid
    if (!(unit.mass > 0.0f)) return 0.0f;
    b2AABB local;
    b2Transform identity;
    identity.SetIdentity();
    shape.ComputeAABB(&local, identity, 0);
    // Lattice centred on the centroid, so a symmetric shape gets symmetric pieces.
    const b2Vec2 c = unit.center;
    const int loX = static_cast<int>(std::floor((local.lowerBound.x - c.x) / step));
    const int hiX = static_cast<int>(std::ceil((local.upperBound.x - c.x) / step));
    const int loY = static_cast<int>(std::floor((local.lowerBound.y - c.y) / step));
    const int hiY = static_cast<int>(std::ceil((local.upperBound.y - c.y) / step));
    const std::size_t first = centres.size();
    for (int j = loY; j <= hiY; ++j)
        for (int i = loX; i <= hiX; ++i) {
            const b2Vec2 p(c.x + (static_cast<float>(i) + 0.5f) * step, c.y + (static_cast<float>(j) + 0.5f) * step);
            if (shape.TestPoint(identity, p)) centres.push_back(b2Mul(pose, p));
        }
    if (centres.size() == first) centres.push_back(b2Mul(pose, c));
    return unit.mass / static_cast<float>(centres.size() - first);
}

void appendOutlinePieces(const b2Shape& shape, const b2Transform& pose, float step, std::vector<OutlinePiece>& pieces) {
    if (!(step > 0.0f)) return;
    if (shape.GetType() == b2Shape::e_circle) {
        const auto& circle = static_cast<const b2CircleShape&>(shape);
        const float r = circle.m_radius;
        const int n = std::max(8, static_cast<int>(std::ceil(2.0f * b2_pi * r / step)));
        const float length = 2.0f * b2_pi * r / static_cast<float>(n);
        for (int k = 0; k < n; ++k) {
            const float a = 2.0f * b2_pi * (static_cast<float>(k) + 0.5f) / static_cast<float>(n);
            const b2Vec2 normal(std::cos(a), std::sin(a));
            pieces.push_back(OutlinePiece{b2Mul(pose, circle.m_p + r * normal), b2Mul(pose.q, normal), length});
        }
        return;
    }
    if (shape.GetType() != b2Shape::e_polygon) return;
    const auto& polygon = static_cast<const b2PolygonShape&>(shape);
    for (int k = 0; k < polygon.m_count; ++k) {
        const b2Vec2 a = polygon.m_vertices[k], b = polygon.m_vertices[(k + 1) % polygon.m_count];
        const float side = (b - a).Length();
        const int n = std::max(1, static_cast<int>(std::ceil(side / step)));
        const b2Vec2 normal = b2Mul(pose.q, polygon.m_normals[k]);
        for (int j = 0; j < n; ++j) {
            const float t = (static_cast<float>(j) + 0.5f) / static_cast<float>(n);
            pieces.push_back(OutlinePiece{b2Mul(pose, a + t * (b - a)), normal, side / static_cast<float>(n)});
        }
    }
}

}  // namespace coupling
