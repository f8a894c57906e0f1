// PNG frames of a scene (see frame_writer.h), written with stb_image_write from Debian's libstb.
#include "frame_writer.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <box2d/box2d.h>
#include <stb_image_write.h>

#include "canvas.h"

namespace fluid_demo {
namespace {

fluid::Vec2 toVec(const b2Vec2& v) { return {v.x, v.y}; }

// Outlines of every fixture of world: polygons, circles (with a radius line, so rotation shows), edges
// and chains. Static bodies grey, kinematic green, dynamic orange (dimmer when asleep), sensors purple.
void drawBodies(const b2World& world, Canvas& canvas) {
    const int thickness = 2;
    for (const b2Body* body = world.GetBodyList(); body; body = body->GetNext()) {
        Rgb color{150, 150, 160};
        if (body->GetType() == b2_kinematicBody) color = Rgb{80, 220, 120};
        if (body->GetType() == b2_dynamicBody) color = body->IsAwake() ? Rgb{255, 170, 40} : Rgb{170, 120, 50};
        const b2Transform& xf = body->GetTransform();
        for (const b2Fixture* fixture = body->GetFixtureList(); fixture; fixture = fixture->GetNext()) {
            const Rgb c = fixture->IsSensor() ? Rgb{190, 90, 220} : color;
            const b2Shape* shape = fixture->GetShape();
            switch (shape->GetType()) {
                case b2Shape::e_circle: {
                    const auto* circle = static_cast<const b2CircleShape*>(shape);
                    const b2Vec2 centre = b2Mul(xf, circle->m_p);
                    const int sides = 32;
                    b2Vec2 previous = centre + b2Vec2(circle->m_radius, 0.0f);
                    for (int k = 1; k <= sides; ++k) {
                        const float angle = 2.0f * b2_pi * float(k) / float(sides);
                        const b2Vec2 next =
                            centre + circle->m_radius * b2Vec2(std::cos(angle), std::sin(angle));
                        canvas.drawSegment(toVec(previous), toVec(next), thickness, c);
                        previous = next;
                    }
                    const b2Vec2 rim = centre + circle->m_radius * xf.q.GetXAxis();
                    canvas.drawSegment(toVec(centre), toVec(rim), thickness, c);
                    break;
                }
                case b2Shape::e_polygon: {
                    const auto* polygon = static_cast<const b2PolygonShape*>(shape);
                    for (int k = 0; k < polygon->m_count; ++k) {
                        const b2Vec2 a = b2Mul(xf, polygon->m_vertices[k]);
                        const b2Vec2 b = b2Mul(xf, polygon->m_vertices[(k + 1) % polygon->m_count]);
                        canvas.drawSegment(toVec(a), toVec(b), thickness, c);
                    }
                    break;
                }
                case b2Shape::e_edge: {
                    const auto* edge = static_cast<const b2EdgeShape*>(shape);
                    canvas.drawSegment(toVec(b2Mul(xf, edge->m_vertex1)), toVec(b2Mul(xf, edge->m_vertex2)),
                                       thickness, c);
                    break;
                }
                case b2Shape::e_chain: {
                    const auto* chain = static_cast<const b2ChainShape*>(shape);
                    for (int k = 0; k + 1 < chain->m_count; ++k) {
                        canvas.drawSegment(toVec(b2Mul(xf, chain->m_vertices[k])),
                                           toVec(b2Mul(xf, chain->m_vertices[k + 1])), thickness, c);
                    }
                    break;
                }
                default:
                    break;
            }
        }
    }
}

}  // namespace

bool FrameWriter::prepare(std::string& error) const {
    std::error_code code;
    std::filesystem::create_directories(folder_, code);
    if (code) {
        error = "cannot create folder " + folder_ + ": " + code.message();
        return false;
    }
    return true;
}

bool FrameWriter::write(const scenes::Scene& scene, int index, std::string& error) const {
    const scenes::SceneBounds& bounds = scene.bounds();
    const fluid::World& world = scene.world();

    // The tank with a margin of 2% of its larger side, so the walls show.
    const float margin = 0.02f * std::max(bounds.width(), bounds.height());
    fluid::Aabb view = bounds.tank;
    view.lower = view.lower - fluid::Vec2{margin, margin};
    view.upper = view.upper + fluid::Vec2{margin, margin};
    Canvas canvas(view, kWidthPixels, Rgb{16, 18, 26});

    const Rgb wall{190, 190, 200};
    const fluid::Aabb& t = bounds.tank;
    const int thickness = 3;
    canvas.drawLine(t.lower, {t.lower.x, t.upper.y}, thickness, wall);
    canvas.drawLine({t.upper.x, t.lower.y}, t.upper, thickness, wall);
    canvas.drawLine(t.lower, {t.upper.x, t.lower.y}, thickness, wall);
    if (!bounds.openTop) canvas.drawLine({t.lower.x, t.upper.y}, t.upper, thickness, wall);

    // Slightly more than half a spacing, so a rest lattice reads as a solid body of water.
    const float radius = std::max(0.75f, 0.55f * world.spacing() * canvas.scale());
    const fluid::Vec2* x = world.positions();
    const fluid::Vec2* v = world.velocities();
    for (int i = 0; i < world.particleCount(); ++i) {
        canvas.fillDisc(x[i], radius, speedColor(fluid::length(v[i]), kSpeedScale));
    }
    // Bodies on top of the particles, so a particle inside a body shows as a dot within its outline.
    if (const b2World* bodies = scene.box2dWorld()) drawBodies(*bodies, canvas);

    char name[64];
    std::snprintf(name, sizeof name, "_%05d.png", index);
    const std::string path = (std::filesystem::path(folder_) / (scene_ + name)).string();
    if (!stbi_write_png(path.c_str(), canvas.width(), canvas.height(), 3, canvas.data(), canvas.width() * 3)) {
        error = "cannot write " + path;
        return false;
    }
    return true;
}

}  // namespace fluid_demo
