#include "railfreq/model/bumpstop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/internal/line_element.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model {

Bumpstop::Bumpstop(std::string name, Attachment a, Attachment b, Axis axis,
                   std::vector<double> deflection_m, std::vector<double> force_n)
    : name_(std::move(name)),
      a_(a),
      b_(b),
      axis_(static_cast<int>(axis)),
      d_(std::move(deflection_m)),
      f_(std::move(force_n)) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument(fmt::format("bumpstop '{}': {}", name_, why));
  };
  if (axis_ < 0 || axis_ > 2) fail("axis must be x, y or z");
  if (d_.size() < 2) fail("the force table needs at least 2 points");
  if (d_.size() != f_.size()) fail("deflection and force tables differ in length");
  for (size_t i = 0; i < d_.size(); ++i) {
    if (!std::isfinite(d_[i]) || !std::isfinite(f_[i])) fail("table values must be finite");
    if (d_[i] < 0.0 || f_[i] < 0.0) fail("deflections and forces must be >= 0");
    if (i > 0 && !(d_[i] > d_[i - 1])) fail("deflections must be strictly increasing");
    if (i > 0 && f_[i] < f_[i - 1]) fail("forces must be non-decreasing");
  }
  if (f_[0] != 0.0) fail("the first force (at the clearance) must be 0");
}

int Bumpstop::Segment(double x) const {
  // Largest i with d_i ≤ x, at most the last segment's index.
  const auto it = std::upper_bound(d_.begin(), d_.end(), x);
  const int i = static_cast<int>(it - d_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(d_.size()) - 2);
}

double Bumpstop::Force(double x) const {
  if (x <= d_[0]) return 0.0;
  const int i = Segment(x);
  return f_[i] + (x - d_[i]) * (f_[i + 1] - f_[i]) / (d_[i + 1] - d_[i]);
}

double Bumpstop::TangentStiffness(double x) const {
  if (x < d_[0]) return 0.0;
  const int i = Segment(x);
  return (f_[i + 1] - f_[i]) / (d_[i + 1] - d_[i]);
}

void Bumpstop::AddForces(const Vehicle& vehicle, const ElementState& s,
                         Eigen::VectorXd* f) const {
  auto tension = [this](double deflection) {
    const double sign = deflection > 0.0 ? 1.0 : (deflection < 0.0 ? -1.0 : 0.0);
    return sign * Force(std::abs(deflection));
  };
  internal::SparseLine sparse;
  if (internal::SparseAlongLine(vehicle, a_, b_, Eigen::Vector3d::Unit(axis_), s, &sparse)) {
    sparse.AddForce(tension(sparse.Elongation()), f);
    return;
  }
  const internal::LineMotion line =
      internal::AlongLine(vehicle, a_, b_, Eigen::Vector3d::Unit(axis_), s, false);
  internal::AddLineForce(line, tension(line.Elongation()), f);
}

bool Bumpstop::AddJacobians(const Vehicle& vehicle, const ElementState& s,
                            ForceJacobians* jac) const {
  const internal::LineMotion line =
      internal::AlongLine(vehicle, a_, b_, Eigen::Vector3d::Unit(axis_), s);
  const double deflection = line.Elongation();
  const double sign = deflection > 0.0 ? 1.0 : (deflection < 0.0 ? -1.0 : 0.0);
  // d/ds [sign(s) F(|s|)] = F'(|s|) on both sides.
  internal::AddLineJacobians(line, sign * Force(std::abs(deflection)),
                             TangentStiffness(std::abs(deflection)), 0.0, jac);
  return true;
}

}  // namespace railfreq::model
