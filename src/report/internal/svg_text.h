#pragma once
// Small SVG writing helpers shared by every SVG writer of report/ (plot_axes.h builds the
// shared plot layout on them).
#include <string>
#include <string_view>

namespace railfreq::report::internal {

/// Coordinates are clamped to ±this (px) before formatting.
inline constexpr double kMaxCoordinate = 1e6;
/// Average advance of a glyph relative to the font size (sans-serif), for layout only.
inline constexpr double kGlyphAdvance = 0.6;

/// Fixed, locale-independent coordinate format: clamped to ±kMaxCoordinate, two decimals,
/// trailing zeros removed, no "-0".
std::string Px(double v);
/// Unicode code points of UTF-8 text.
std::size_t CodePoints(std::string_view text);
/// Estimated width (px) of text at a font size (px): code points × font × kGlyphAdvance.
double TextWidth(std::string_view text, double font);
/// Element-id prefix check: non-empty, letters, digits, '-', '_' only.
bool ValidId(std::string_view id);
/// Appends the XML declaration, the opening <svg> element (id when not empty, width, height,
/// viewBox, font family) and, when not empty, <title> and <desc> (escaped).
void AppendSvgOpening(std::string& out, double width, double height, std::string_view title,
                      std::string_view subtitle, std::string_view id = {});
/// Appends <text x y font-size text-anchor extra>escaped text</text>\n.
void AppendText(std::string& out, double x, double y, double font, const char* anchor,
                std::string_view text, std::string_view extra = {});

}  // namespace railfreq::report::internal
