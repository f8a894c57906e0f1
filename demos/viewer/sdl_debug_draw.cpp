// The viewer's debug-draw renderers (see sdl_debug_draw.h).
#include "sdl_debug_draw.h"

#include <algorithm>
#include <cmath>

namespace viewer {
namespace {

SDL_Color unpack(std::uint32_t argb) {
    return {Uint8(argb >> 16), Uint8(argb >> 8), Uint8(argb), Uint8(argb >> 24)};
}

SDL_Color toSdl(const b2Color& c, float alpha) {
    const auto channel = [](float v) { return Uint8(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return {channel(c.r), channel(c.g), channel(c.b), channel(alpha)};
}

fluid::Vec2 toVec(const b2Vec2& v) { return {v.x, v.y}; }

constexpr int kCircleSides = 24;

}  // namespace

void SdlFluidDraw::drawParticles(const fluid::Vec2* positions, const std::uint32_t* colors, int count,
                                 float radius) {
    if (count <= 0 || !positions) return;
    const std::uint32_t* use = overrideColors_ && overrideCount_ == count ? overrideColors_ : colors;
    const float half = std::max(0.75f, particleScale_ * radius * camera_->scale());
    vertices_.resize(std::size_t(count) * 4);
    indices_.resize(std::size_t(count) * 6);
    for (int i = 0; i < count; ++i) {
        const SDL_FPoint c = camera_->toPixels(positions[i]);
        const SDL_Color color = unpack(use ? use[i] : 0xff3080ffu);
        SDL_Vertex* v = &vertices_[std::size_t(i) * 4];
        v[0] = {{c.x - half, c.y - half}, color, {0, 0}};
        v[1] = {{c.x + half, c.y - half}, color, {0, 0}};
        v[2] = {{c.x + half, c.y + half}, color, {0, 0}};
        v[3] = {{c.x - half, c.y + half}, color, {0, 0}};
        int* k = &indices_[std::size_t(i) * 6];
        const int base = i * 4;
        k[0] = base;
        k[1] = base + 1;
        k[2] = base + 2;
        k[3] = base;
        k[4] = base + 2;
        k[5] = base + 3;
    }
    SDL_SetRenderDrawBlendMode(renderer_, SDL_BLENDMODE_NONE);
    SDL_RenderGeometry(renderer_, nullptr, vertices_.data(), int(vertices_.size()), indices_.data(),
                       int(indices_.size()));
    overrideColors_ = nullptr;
    overrideCount_ = 0;
}

void SdlFluidDraw::drawSegment(fluid::Vec2 a, fluid::Vec2 b, std::uint32_t color) {
    const SDL_Color c = unpack(color);
    const SDL_FPoint pa = camera_->toPixels(a), pb = camera_->toPixels(b);
    SDL_SetRenderDrawColor(renderer_, c.r, c.g, c.b, 255);
    SDL_RenderDrawLineF(renderer_, pa.x, pa.y, pb.x, pb.y);
}

void SdlFluidDraw::drawContact(fluid::Vec2 point, fluid::Vec2 normal, std::uint32_t color) {
    const float length = 6.0f / camera_->scale();  // 6 pixels whatever the zoom
    drawSegment(point, point + length * normal, color);
}

void SdlBox2dDraw::drawFixtures(b2World& world) {
    const uint32 savedFlags = GetFlags();
    SetFlags(e_shapeBit);
    world.SetDebugDraw(this);
    world.DebugDraw();
    world.SetDebugDraw(nullptr);  // b2World has one slot; leave it empty rather than pointing here
    SetFlags(savedFlags);
}

void SdlBox2dDraw::fillConvex(const b2Vec2* vertices, int count, const b2Color& color, float alpha) {
    if (count < 3) return;
    const SDL_Color c = toSdl(color, alpha);
    vertices_.resize(std::size_t(count));
    for (int k = 0; k < count; ++k) vertices_[k] = {camera_->toPixels(toVec(vertices[k])), c, {0, 0}};
    indices_.clear();
    for (int k = 1; k + 1 < count; ++k) indices_.insert(indices_.end(), {0, k, k + 1});
    SDL_SetRenderDrawBlendMode(renderer_, SDL_BLENDMODE_BLEND);
    SDL_RenderGeometry(renderer_, nullptr, vertices_.data(), count, indices_.data(), int(indices_.size()));
    SDL_SetRenderDrawBlendMode(renderer_, SDL_BLENDMODE_NONE);
}

void SdlBox2dDraw::outline(const b2Vec2* vertices, int count, const b2Color& color) {
    if (count < 2) return;
    points_.resize(std::size_t(count) + 1);
    for (int k = 0; k < count; ++k) points_[k] = camera_->toPixels(toVec(vertices[k]));
    points_[count] = points_[0];
    const SDL_Color c = toSdl(color, 1.0f);
    SDL_SetRenderDrawColor(renderer_, c.r, c.g, c.b, 255);
    SDL_RenderDrawLinesF(renderer_, points_.data(), count + 1);
}

void SdlBox2dDraw::DrawPolygon(const b2Vec2* vertices, int32 vertexCount, const b2Color& color) {
    outline(vertices, vertexCount, color);
}

void SdlBox2dDraw::DrawSolidPolygon(const b2Vec2* vertices, int32 vertexCount, const b2Color& color) {
    fillConvex(vertices, vertexCount, color, 0.5f);
    outline(vertices, vertexCount, color);
}

void SdlBox2dDraw::DrawCircle(const b2Vec2& center, float radius, const b2Color& color) {
    b2Vec2 rim[kCircleSides];
    for (int k = 0; k < kCircleSides; ++k) {
        const float angle = 2.0f * b2_pi * float(k) / float(kCircleSides);
        rim[k] = center + radius * b2Vec2(std::cos(angle), std::sin(angle));
    }
    outline(rim, kCircleSides, color);
}

void SdlBox2dDraw::DrawSolidCircle(const b2Vec2& center, float radius, const b2Vec2& axis, const b2Color& color) {
    b2Vec2 rim[kCircleSides];
    for (int k = 0; k < kCircleSides; ++k) {
        const float angle = 2.0f * b2_pi * float(k) / float(kCircleSides);
        rim[k] = center + radius * b2Vec2(std::cos(angle), std::sin(angle));
    }
    fillConvex(rim, kCircleSides, color, 0.5f);
    outline(rim, kCircleSides, color);
    DrawSegment(center, center + radius * axis, color);  // the radius line shows the rotation
}

void SdlBox2dDraw::DrawSegment(const b2Vec2& p1, const b2Vec2& p2, const b2Color& color) {
    const SDL_FPoint a = camera_->toPixels(toVec(p1)), b = camera_->toPixels(toVec(p2));
    const SDL_Color c = toSdl(color, 1.0f);
    SDL_SetRenderDrawColor(renderer_, c.r, c.g, c.b, 255);
    SDL_RenderDrawLineF(renderer_, a.x, a.y, b.x, b.y);
}

void SdlBox2dDraw::DrawTransform(const b2Transform& xf) {
    const float length = 20.0f / camera_->scale();  // 20 pixels whatever the zoom
    DrawSegment(xf.p, xf.p + length * xf.q.GetXAxis(), b2Color(1.0f, 0.0f, 0.0f));
    DrawSegment(xf.p, xf.p + length * xf.q.GetYAxis(), b2Color(0.0f, 1.0f, 0.0f));
}

void SdlBox2dDraw::DrawPoint(const b2Vec2& p, float size, const b2Color& color) {
    const SDL_FPoint c = camera_->toPixels(toVec(p));
    const SDL_Color sdl = toSdl(color, 1.0f);
    SDL_SetRenderDrawColor(renderer_, sdl.r, sdl.g, sdl.b, 255);
    const SDL_FRect rect{c.x - 0.5f * size, c.y - 0.5f * size, size, size};
    SDL_RenderFillRectF(renderer_, &rect);
}

}  // namespace viewer
