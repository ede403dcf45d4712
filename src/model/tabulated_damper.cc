#include "railfreq/model/tabulated_damper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/internal/line_element.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model {

TabulatedDamper::TabulatedDamper(std::string name, Attachment a, Attachment b,
                                 const Eigen::Vector3d& direction, std::vector<double> velocity_mps,
                                 std::vector<double> force_n)
    : name_(std::move(name)), a_(a), b_(b), v_(std::move(velocity_mps)), f_(std::move(force_n)) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument(fmt::format("tabulated damper '{}': {}", name_, why));
  };
  n_ = internal::UnitLineDirection("tabulated damper", name_, direction, a_, b_);
  if (v_.size() < 2) fail("the force-velocity table needs at least 2 points");
  if (v_.size() != f_.size()) fail("velocity and force tables differ in length");
  double scale = 0.0;
  for (size_t i = 0; i < v_.size(); ++i) {
    if (!std::isfinite(v_[i]) || !std::isfinite(f_[i])) fail("table values must be finite");
    if (i > 0 && !(v_[i] > v_[i - 1])) fail("velocities must be strictly increasing");
    if (i > 0 && f_[i] < f_[i - 1]) fail("forces must be non-decreasing (a passive damper)");
    scale = std::max(scale, std::abs(f_[i]));
  }
  const double f0 = Force(0.0);
  if (!(std::abs(f0) <= 1e-9 * scale)) {
    fail(fmt::format("the table must give F(0) = 0, it gives {} N", f0));
  }
}

int TabulatedDamper::Segment(double v) const {
  // Largest i with v_i ≤ v, clamped to [0, n − 2]: at a node, the segment above it.
  const auto it = std::upper_bound(v_.begin(), v_.end(), v);
  const int i = static_cast<int>(it - v_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(v_.size()) - 2);
}

double InterpolateForceTable(const std::vector<double>& vt, const std::vector<double>& ft, double v) {
  // Largest i with v_i ≤ v, clamped to [0, n − 2].
  const auto it = std::upper_bound(vt.begin(), vt.end(), v);
  const int i = std::clamp(static_cast<int>(it - vt.begin()) - 1, 0, static_cast<int>(vt.size()) - 2);
  return ft[i] + (v - vt[i]) * (ft[i + 1] - ft[i]) / (vt[i + 1] - vt[i]);
}

double TabulatedDamper::Force(double v) const { return InterpolateForceTable(v_, f_, v); }

double TabulatedDamper::TangentDamping(double v) const {
  const int i = Segment(v);
  return (f_[i + 1] - f_[i]) / (v_[i + 1] - v_[i]);
}

void TabulatedDamper::AddForces(const Vehicle& vehicle, const ElementState& s,
                                Eigen::VectorXd* f) const {
  internal::SparseLine sparse;
  if (internal::SparseAlongLine(vehicle, a_, b_, n_, s, &sparse)) {
    sparse.AddForce(Force(sparse.Rate()), f);
    return;
  }
  const internal::LineMotion line = internal::AlongLine(vehicle, a_, b_, n_, s, false);
  internal::AddLineForce(line, Force(line.Rate()), f);
}

bool TabulatedDamper::AddJacobians(const Vehicle& vehicle, const ElementState& s,
                                   ForceJacobians* jac) const {
  const internal::LineMotion line = internal::AlongLine(vehicle, a_, b_, n_, s);
  internal::AddLineJacobians(line, Force(line.Rate()), 0.0, TangentDamping(line.Rate()), jac);
  return true;
}

}  // namespace railfreq::model
