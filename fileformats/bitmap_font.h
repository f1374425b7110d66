#pragma once
// A tiny 5x7 bitmap font for the spectrogram's axis labels: digits, '.', '-', '+', ':', '(', ')',
// ' ' and the letters of "time (s)", "Hz", "k", "dB" and of the comparison picture's titles
// ("reference", "candidate", "difference", "channel", "louder").

#include <array>
#include <cstdint>
#include <string_view>

#include "fileformats/rgb_image.h"

namespace msd::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // one blank column between characters

// Seven rows, top first; bit 4 is the leftmost pixel. nullptr when c is not in the font.
const std::array<std::uint8_t, kGlyphHeight>* FindGlyph(char c);

// Width in pixels of text drawn with DrawText (no trailing gap).
int TextWidth(std::string_view text);

// Draws text with its top-left corner at (x, y). Characters not in the font leave a gap.
void DrawText(RgbImage& image, int x, int y, std::string_view text, Rgb colour);

}  // namespace msd::render
