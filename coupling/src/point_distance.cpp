// Point-to-proxy distance in closed form (see point_distance.h).
#include "point_distance.h"

#include <algorithm>
#include <cmath>

namespace coupling {

PointDistance pointToProxy(const b2DistanceProxy& proxy, const b2Vec2& p) {
    const b2Vec2* v = proxy.m_vertices;
    const int n = proxy.m_count;
    PointDistance out;
    out.closest = v[0];
    float best = (p - v[0]).LengthSquared();
    bool inside = n >= 3;
    // Every edge (a segment has one, walked both ways to no harm): the nearest point on it, and
    // whether p lies on its inner side (left of a counter-clockwise edge).
    const int edges = n >= 3 ? n : n - 1;
    for (int i = 0; i < edges; ++i) {
        const b2Vec2 a = v[i], b = v[i + 1 < n ? i + 1 : 0];
        const b2Vec2 e = b - a, ap = p - a;
        inside = inside && b2Cross(e, ap) >= 0.0f;
        const float length2 = e.LengthSquared();
        const float t = length2 > 0.0f ? std::clamp(b2Dot(ap, e) / length2, 0.0f, 1.0f) : 0.0f;
        const b2Vec2 q = a + t * e;
        const float d2 = (p - q).LengthSquared();
        if (d2 < best) {
            best = d2;
            out.closest = q;
        }
    }
    if (inside) {
        out.distance = 0.0f;
        out.closest = p;
        return out;
    }
    out.distance = std::sqrt(best);
    return out;
}

}  // namespace coupling
