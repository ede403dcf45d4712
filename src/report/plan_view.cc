#include "railfreq/report/plan_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include <fmt/format.h>

#include "report/internal/plot_axes.h"
#include "report/internal/svg_text.h"

#include "railfreq/report/svg_plot.h"

namespace railfreq::report {
namespace {

using internal::Px;
using internal::TextWidth;

// --- Plan view layout (px) ---------------------------------------------------------
constexpr double kPlanPad = 16.0;
constexpr double kPlanTop = 28.0;           // room for the "forward" arrow
constexpr double kPlanTargetWidth = 880.0;  // drawing width for the x extent
constexpr double kPlanMaxHeight = 420.0;    // drawing height cap
constexpr double kPlanMargin = 12.0;        // around the outlines
constexpr double kLabelFont = 11.0;
constexpr double kLabelRow = 15.0;
constexpr double kMaxScaleFraction = 10.0;

struct Point {
  double x, y;
};
using Outline = std::array<Point, 4>;

/// Corner offsets of a body's rectangle from its centre.
Outline CornersOf(const PlanViewBody& b) {
  const double hx = b.length_m / 2.0, hy = b.width_m / 2.0;
  return Outline{{{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}}};
}

void Validate(const std::vector<PlanViewBody>& bodies, const std::string& id,
              double scale_fraction) {
  if (!internal::ValidId(id))
    throw std::invalid_argument(fmt::format("RenderPlanView: id \"{}\" is invalid", id));
  if (!(scale_fraction > 0.0 && scale_fraction <= kMaxScaleFraction)) {
    throw std::invalid_argument(fmt::format("RenderPlanView: scale_fraction {} is not in (0, {}]",
                                            scale_fraction, kMaxScaleFraction));
  }
  for (const PlanViewBody& b : bodies) {
    if (!(std::isfinite(b.length_m) && b.length_m > 0.0 && std::isfinite(b.width_m) &&
          b.width_m > 0.0)) {
      throw std::invalid_argument(fmt::format(
          "RenderPlanView: body \"{}\": length {} m and width {} m must be > 0 and finite", b.name,
          b.length_m, b.width_m));
    }
    if (!(std::isfinite(b.x_m) && std::isfinite(b.y_m) && std::isfinite(b.lateral_m.real()) &&
          std::isfinite(b.lateral_m.imag()) && std::isfinite(b.yaw_rad.real()) &&
          std::isfinite(b.yaw_rad.imag()))) {
      throw std::invalid_argument(
          fmt::format("RenderPlanView: body \"{}\": position and shape must be finite", b.name));
    }
  }
}

/// The outlines in the vehicle frame (m): at rest and displaced, with the drawing scale.
struct PlanGeometry {
  std::vector<Outline> rest, moved;
  std::vector<Point> moved_centre;
  double vehicle_width = 0.0;  ///< y extent of the outlines at rest
  double scale = 0.0;          ///< magnification of the shape; 0: no displacement
  double x_lo = -1.0, x_hi = 1.0, y_lo = -0.5, y_hi = 0.5;  ///< extent of the displaced outlines
};

PlanGeometry ComputeGeometry(const std::vector<PlanViewBody>& bodies, double scale_fraction) {
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;
  double largest = 0.0;
  bool first = true;
  for (const PlanViewBody& b : bodies) {
    for (const Point& r : CornersOf(b)) {
      const double x = b.x_m + r.x, y = b.y_m + r.y;
      if (first) {
        x_lo = x_hi = x;
        y_lo = y_hi = y;
        first = false;
      }
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
      const double psi = b.yaw_rad.real();
      largest = std::max(largest, std::hypot(-psi * r.y, b.lateral_m.real() + psi * r.x));
    }
  }
  PlanGeometry g;
  g.vehicle_width = y_hi - y_lo;
  g.scale = largest > 0.0 ? scale_fraction * g.vehicle_width / largest : 0.0;
  g.rest.resize(bodies.size());
  g.moved.resize(bodies.size());
  g.moved_centre.resize(bodies.size());
  if (bodies.empty()) return g;
  g.x_lo = x_lo, g.x_hi = x_hi, g.y_lo = y_lo, g.y_hi = y_hi;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const PlanViewBody& b = bodies[i];
    const double angle = g.scale * b.yaw_rad.real();
    const double c = std::cos(angle), s = std::sin(angle);
    const Point centre{b.x_m, b.y_m + g.scale * b.lateral_m.real()};
    g.moved_centre[i] = centre;
    const Outline corners = CornersOf(b);
    for (std::size_t k = 0; k < 4; ++k) {
      const Point& r = corners[k];
      g.rest[i][k] = {b.x_m + r.x, b.y_m + r.y};
      g.moved[i][k] = {centre.x + c * r.x - s * r.y, centre.y + s * r.x + c * r.y};
      g.x_lo = std::min(g.x_lo, g.moved[i][k].x);
      g.x_hi = std::max(g.x_hi, g.moved[i][k].x);
      g.y_lo = std::min(g.y_lo, g.moved[i][k].y);
      g.y_hi = std::max(g.y_hi, g.moved[i][k].y);
    }
  }
  return g;
}

/// Metres to px: equal scales, y up, a fixed margin around the outlines.
struct PlanMapping {
  double k = 1.0;                             ///< px per m
  double x_lo = 0.0, y_lo = 0.0, y_hi = 0.0;  ///< extent with the margin (m)
  double left = kPlanPad, top = kPlanTop;
  double draw_w = 0.0, draw_h = 0.0;
  Point operator()(const Point& p) const {
    return Point{left + (p.x - x_lo) * k, top + (y_hi - p.y) * k};
  }
  std::string Points(const Outline& corners) const {
    std::string s;
    for (std::size_t j = 0; j < corners.size(); ++j) {
      const Point p = (*this)(corners[j]);
      if (j > 0) s += ' ';
      s += Px(p.x) + "," + Px(p.y);
    }
    return s;
  }
};

PlanMapping MapFor(const PlanGeometry& g) {
  double bx_lo = g.x_lo, bx_hi = g.x_hi, by_lo = g.y_lo, by_hi = g.y_hi;
  double k = (kPlanTargetWidth - 2.0 * kPlanMargin) / (bx_hi - bx_lo);
  if ((by_hi - by_lo) * k > kPlanMaxHeight - 2.0 * kPlanMargin) {
    k = (kPlanMaxHeight - 2.0 * kPlanMargin) / (by_hi - by_lo);
  }
  bx_lo -= kPlanMargin / k;
  bx_hi += kPlanMargin / k;
  by_lo -= kPlanMargin / k;
  by_hi += kPlanMargin / k;
  PlanMapping m;
  m.k = k;
  m.x_lo = bx_lo;
  m.y_lo = by_lo;
  m.y_hi = by_hi;
  m.draw_w = (bx_hi - bx_lo) * k;
  m.draw_h = (by_hi - by_lo) * k;
  return m;
}

/// A body name below the drawing, in the first row where it does not overlap.
struct Label {
  std::size_t body;
  double x, w;
  int row;
};

/// The labels, left to right, and the number of rows they take.
std::vector<Label> PlaceLabels(const std::vector<PlanViewBody>& bodies, const PlanMapping& map,
                               std::size_t* rows) {
  std::vector<Label> labels;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name.empty()) continue;
    labels.push_back({i, map({bodies[i].x_m, 0.0}).x, TextWidth(bodies[i].name, kLabelFont), 0});
  }
  std::stable_sort(labels.begin(), labels.end(),
                   [](const Label& a, const Label& b) { return a.x < b.x; });
  std::vector<double> row_end;  // right edge of the last label in each row
  for (Label& l : labels) {
    const double lo = l.x - l.w / 2.0 - 4.0;
    std::size_t r = 0;
    while (r < row_end.size() && row_end[r] > lo) ++r;
    if (r == row_end.size()) row_end.push_back(0.0);
    row_end[r] = l.x + l.w / 2.0 + 4.0;
    l.row = static_cast<int>(r);
  }
  *rows = row_end.size();
  return labels;
}

/// The "forward" arrow and, if it is in view, the track centre line.
void AppendOrientation(std::string& out, const PlanMapping& map) {
  const double ax1 = map.left + map.draw_w, ax0 = ax1 - 60.0, ay = 14.0;
  out += fmt::format(
      "<g class=\"orientation\" stroke=\"#404040\" fill=\"#404040\">"
      "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke-width=\"1.2\"/>"
      "<polygon points=\"{1},{2} {3},{4} {3},{5}\" stroke=\"none\"/>"
      "<text x=\"{6}\" y=\"{7}\" font-size=\"{8}\" text-anchor=\"end\" "
      "stroke=\"none\">forward</text>"
      "</g>\n",
      Px(ax0), Px(ax1), Px(ay), Px(ax1 - 7.0), Px(ay - 3.5), Px(ay + 3.5), Px(ax0 - 6.0),
      Px(ay + 4.0), Px(kLabelFont));
  if (0.0 >= map.y_lo && 0.0 <= map.y_hi) {
    const double y0 = map({0.0, 0.0}).y;
    out += fmt::format(
        "<line class=\"centre-line\" x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" "
        "stroke=\"#b0b0b0\" "
        "stroke-width=\"0.8\" stroke-dasharray=\"10 4 2 4\"/>\n",
        Px(map.left), Px(map.left + map.draw_w), Px(y0));
  }
}

/// The outlines at rest (grey), then the displaced ones with their centres.
void AppendOutlines(std::string& out, const PlanGeometry& g, const PlanMapping& map) {
  out += "<g class=\"rest\" fill=\"none\" stroke=\"#9e9e9e\" stroke-width=\"0.8\">\n";
  for (std::size_t i = 0; i < g.rest.size(); ++i) {
    out += fmt::format("<polygon class=\"rest-outline\" data-body=\"{}\" points=\"{}\"/>\n", i,
                       map.Points(g.rest[i]));
  }
  out += "</g>\n<g class=\"shape\" stroke-width=\"1.6\" stroke-linejoin=\"round\">\n";
  for (std::size_t i = 0; i < g.moved.size(); ++i) {
    const char* colour = internal::ColourWithoutBlack(i);
    const Point c = map(g.moved_centre[i]);
    out += fmt::format(
        "<polygon class=\"displaced\" data-body=\"{}\" points=\"{}\" fill=\"{}\" "
        "fill-opacity=\"0.1\" stroke=\"{}\"/>\n"
        "<circle class=\"centre\" data-body=\"{}\" cx=\"{}\" cy=\"{}\" r=\"2\" fill=\"{}\" "
        "stroke=\"none\"/>\n",
        i, map.Points(g.moved[i]), colour, colour, i, Px(c.x), Px(c.y), colour);
  }
  out += "</g>\n";
}

void AppendLabels(std::string& out, const std::vector<PlanViewBody>& bodies,
                  const std::vector<Label>& labels, const PlanMapping& map, double labels_top) {
  if (labels.empty()) return;
  out += "<g class=\"labels\">\n";
  for (const Label& l : labels) {
    const double ty = labels_top + (static_cast<double>(l.row) + 0.8) * kLabelRow;
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#d0d0d0\" "
        "stroke-width=\"0.8\"/>"
        "<text x=\"{0}\" y=\"{3}\" font-size=\"{4}\" text-anchor=\"middle\" "
        "fill=\"{5}\">{6}</text>\n",
        Px(l.x), Px(map.top + map.draw_h), Px(ty - kLabelFont), Px(ty), Px(kLabelFont),
        internal::ColourWithoutBlack(l.body), XmlEscape(bodies[l.body].name));
  }
  out += "</g>\n";
}

}  // namespace

std::string RenderPlanView(const std::vector<PlanViewBody>& bodies, const std::string& id,
                           double scale_fraction) {
  Validate(bodies, id, scale_fraction);
  const PlanGeometry g = ComputeGeometry(bodies, scale_fraction);
  const PlanMapping map = MapFor(g);
  std::size_t label_rows = 0;
  const std::vector<Label> labels = PlaceLabels(bodies, map, &label_rows);
  const double labels_top = map.top + map.draw_h + 14.0;
  const double notes_top = labels_top + static_cast<double>(label_rows) * kLabelRow + 10.0;
  std::vector<std::string> notes;
  notes.push_back("Plan view: forward (x) to the right, left (y) up; grey: at rest.");
  if (g.scale > 0.0) {
    notes.push_back(fmt::format(
        "Real part of the mode shape, magnified {:.3g}\u00d7: the largest displacement is "
        "drawn as {:.0f} % of the vehicle width ({:.3g} m).",
        g.scale, scale_fraction * 100.0, scale_fraction * g.vehicle_width));
  } else {
    notes.push_back("The shape has no lateral or yaw displacement (real part).");
  }
  double width = map.left + map.draw_w + kPlanPad;
  for (const std::string& n : notes) {
    width = std::max(width, map.left + TextWidth(n, internal::kNotesFont) + kPlanPad);
  }
  for (const Label& l : labels) width = std::max(width, l.x + l.w / 2.0 + kPlanPad);
  const double height =
      notes_top + static_cast<double>(notes.size()) * internal::kNotesRow + kPlanPad;

  std::string out;
  internal::AppendSvgOpening(out, width, height, "Mode shape, plan view", "", id);
  internal::AppendBackground(out, width, height);
  AppendOrientation(out, map);
  AppendOutlines(out, g, map);
  AppendLabels(out, bodies, labels, map, labels_top);
  internal::AppendNotes(out, map.left, notes_top, notes);
  out += "</svg>\n";
  return out;
}

}  // namespace railfreq::report
