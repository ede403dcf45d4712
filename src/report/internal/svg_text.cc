#include "report/internal/svg_text.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "railfreq/report/svg_plot.h"

namespace railfreq::report::internal {

std::string Px(double v) {
  v = std::clamp(v, -kMaxCoordinate, kMaxCoordinate);
  double r = std::round(v * 100.0) / 100.0;
  if (r == 0.0) r = 0.0;  // turns −0 into +0
  std::string s = fmt::format("{:.2f}", r);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::size_t CodePoints(std::string_view text) {
  std::size_t n = 0;
  for (unsigned char c : text) n += (c & 0xC0) != 0x80;
  return n;
}

double TextWidth(std::string_view text, double font) {
  return static_cast<double>(CodePoints(text)) * font * kGlyphAdvance;
}

bool ValidId(std::string_view id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '-' || c == '_';
  });
}

void AppendSvgOpening(std::string& out, double width, double height, std::string_view title,
                      std::string_view subtitle, std::string_view id) {
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"{2} width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\">\n",
      Px(width), Px(height), id.empty() ? std::string() : fmt::format(" id=\"{}\"", id));
  if (!title.empty()) out += fmt::format("<title>{}</title>\n", XmlEscape(title));
  if (!subtitle.empty()) out += fmt::format("<desc>{}</desc>\n", XmlEscape(subtitle));
}

void AppendText(std::string& out, double x, double y, double font, const char* anchor,
                std::string_view text, std::string_view extra) {
  out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{}\"{}>{}</text>\n",
                     Px(x), Px(y), Px(font), anchor, extra, XmlEscape(text));
}

}  // namespace railfreq::report::internal
