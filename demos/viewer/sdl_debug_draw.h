// The viewer's renderers for the library's two debug-draw interfaces: fluid::DebugDraw (particles,
// springs, container, contacts) and Box2D's b2Draw (fixtures), both drawing through a Camera.
#pragma once

#include <cstdint>
#include <vector>

#include <SDL.h>
#include <box2d/box2d.h>
#include <fluid/debug_draw.h>

#include "camera.h"

namespace viewer {

/// fluid::DebugDraw on an SDL renderer: particles as filled squares (one SDL_RenderGeometry call per
/// batch), segments as lines, contacts as short normals.
class SdlFluidDraw : public fluid::DebugDraw {
public:
    SdlFluidDraw(SDL_Renderer* renderer, const Camera& camera) : renderer_(renderer), camera_(&camera) {}

    /// Colours to draw the next particle batch in instead of its own (0xAARRGGBB, in the world's column
    /// order), e.g. by speed; used only when the batch has exactly `count` particles. Null = own colours.
    void overrideColors(const std::uint32_t* colors, int count) {
        overrideColors_ = colors;
        overrideCount_ = count;
    }

    /// Half the side of a particle's square as a multiple of the radius drawParticles is given (half a
    /// spacing): 1.3 (the default) makes a rest lattice read as a body of water, less leaves gaps.
    void setParticleScale(float scale) { particleScale_ = scale; }

    void drawParticles(const fluid::Vec2* positions, const std::uint32_t* colors, int count, float radius) override;
    void drawSegment(fluid::Vec2 a, fluid::Vec2 b, std::uint32_t color) override;
    void drawContact(fluid::Vec2 point, fluid::Vec2 normal, std::uint32_t color) override;

private:
    SDL_Renderer* renderer_;
    const Camera* camera_;
    const std::uint32_t* overrideColors_ = nullptr;
    int overrideCount_ = 0;
    float particleScale_ = 1.3f;
    std::vector<SDL_Vertex> vertices_;  // reused from frame to frame
    std::vector<int> indices_;
};

/// b2Draw on an SDL renderer: solid shapes filled half transparent with an opaque outline, in the
/// colours Box2D picks per body type and state.
class SdlBox2dDraw : public b2Draw {
public:
    SdlBox2dDraw(SDL_Renderer* renderer, const Camera& camera) : renderer_(renderer), camera_(&camera) {}

    /// Draws every fixture of world (b2World::DebugDraw with e_shapeBit), then resets the world's debug
    /// draw slot to null so the world keeps no pointer to this object; this object's flags are restored.
    void drawFixtures(b2World& world);

    void DrawPolygon(const b2Vec2* vertices, int32 vertexCount, const b2Color& color) override;
    void DrawSolidPolygon(const b2Vec2* vertices, int32 vertexCount, const b2Color& color) override;
    void DrawCircle(const b2Vec2& center, float radius, const b2Color& color) override;
    void DrawSolidCircle(const b2Vec2& center, float radius, const b2Vec2& axis, const b2Color& color) override;
    void DrawSegment(const b2Vec2& p1, const b2Vec2& p2, const b2Color& color) override;
    void DrawTransform(const b2Transform& xf) override;
    void DrawPoint(const b2Vec2& p, float size, const b2Color& color) override;

private:
    void fillConvex(const b2Vec2* vertices, int count, const b2Color& color, float alpha);
    void outline(const b2Vec2* vertices, int count, const b2Color& color);

    SDL_Renderer* renderer_;
    const Camera* camera_;
    std::vector<SDL_Vertex> vertices_;
    std::vector<int> indices_;
    std::vector<SDL_FPoint> points_;
};

}  // namespace viewer
