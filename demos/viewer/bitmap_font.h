// A tiny 5x7 pixel font (digits, A-Z and a few symbols) drawn with SDL_RenderFillRects, so the viewer
// needs no SDL_ttf. Lower-case letters are drawn as capitals; characters without a glyph as '?'.
#pragma once

#include <cstdint>
#include <string>

#include <SDL.h>

namespace viewer {

/// Glyph size in font pixels; a glyph is drawn `scale` screen pixels per font pixel.
inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
/// Horizontal distance from one glyph to the next, and from one line to the next [font pixels].
inline constexpr int kGlyphAdvance = 6;
inline constexpr int kLineAdvance = 10;

/// The seven rows of a character's glyph, top row first; bit 4 of a row is its leftmost pixel.
const std::uint8_t* glyphRows(char c);

/// Width of text drawn at that scale [screen pixels].
int textWidth(const std::string& text, int scale);

/// Draws text with its top-left corner at (x, y) [screen pixels], in the given colour, each font
/// pixel a scale x scale square.
void drawText(SDL_Renderer* renderer, int x, int y, const std::string& text, int scale, SDL_Color color);

}  // namespace viewer
