#pragma once
// The metrics of draw_text's built-in bitmap font (BitmapFont.cpp), private to spsph::io, for
// laying text out around the plot.

namespace spsph::io::detail {

constexpr int glyph_advance = 6;  // 5 columns + 1 of spacing
constexpr int glyph_height = 9;

}  // namespace spsph::io::detail
