#pragma once
/// The plan-view drawing of a mode shape (the onset shape of the stability report): the
/// bodies as rectangles, at rest and displaced by the real part of the shape.
#include <complex>
#include <string>
#include <vector>

namespace railfreq::report {

/// One body in plan view (x forward, y left) for the mode-shape drawing.
struct PlanViewBody {
  std::string name;
  double x_m = 0.0, y_m = 0.0;          ///< centre in the vehicle frame
  double length_m = 1.0, width_m = 1.0; ///< outline drawn as a rectangle, each > 0
  std::complex<double> lateral_m{0.0, 0.0}, yaw_rad{0.0, 0.0};  ///< mode-shape components
};

/// The plan-view mode-shape drawing (standalone SVG, with a viewBox), x to the right
/// (forward), y up (left), equal scales. Each body: its outline at rest
///   <polygon class="rest-outline" data-body="i" …/>   thin grey
/// and displaced by the real part of the shape,
///   <polygon class="displaced" data-body="i" …/>
/// centre moved laterally by s·Re(lateral_m) and the rectangle rotated about its centre
/// by s·Re(yaw_rad), where the drawing scale s makes the largest displacement of any
/// corner, |(−Re ψ·r_y, Re y + Re ψ·r_x)| for corner offsets (r_x, r_y), equal to
/// scale_fraction × the vehicle's width (the y extent of all outlines at rest). Body
/// names label the outlines; <g class="notes"> states the scale.
/// @throws std::invalid_argument if id is empty or not letters, digits, '-', '_'; a
///         length or width is not > 0 and finite, a position or shape component is not
///         finite, or scale_fraction is not in (0, 10].
std::string RenderPlanView(const std::vector<PlanViewBody>& bodies, const std::string& id,
                           double scale_fraction = 0.3);

}  // namespace railfreq::report
