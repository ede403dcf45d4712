#include "railfreq/model/bushing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "model/internal/point_combination.h"
#include "railfreq/model/rotation.h"
#include "railfreq/model/sparse_point_motion.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::model {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

void CheckMatrix(const std::string& name, const char* what, const Matrix6d& x) {
  if (!x.allFinite()) {
    throw std::invalid_argument(fmt::format("bushing '{}': {} has a non-finite entry", name, what));
  }
  const double scale = x.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    if (x(i, i) < 0.0) {
      throw std::invalid_argument(
          fmt::format("bushing '{}': {} has a negative diagonal entry ({},{}) = {}", name, what,
                      i, i, x(i, i)));
    }
    for (int j = i + 1; j < 6; ++j) {
      if (std::abs(x(i, j) - x(j, i)) > 1e-9 * scale) {
        throw std::invalid_argument(fmt::format(
            "bushing '{}': {} is not symmetric: ({},{}) = {} but ({},{}) = {}", name, what, i,
            j, x(i, j), j, i, x(j, i)));
      }
    }
  }
}

void CheckAttachment(const std::string& name, const Attachment& a) {
  if (a.kind != Attachment::Kind::kGround && a.kind != Attachment::Kind::kBody) {
    throw std::invalid_argument(
        fmt::format("bushing '{}': an end must be a body point or the ground", name));
  }
}

void CheckSamePoint(const Vehicle& v, const std::string& name, const Attachment& a,
                    const Attachment& b) {
  if (a.kind != Attachment::Kind::kBody || b.kind != Attachment::Kind::kBody) return;
  const Eigen::Vector3d pa = v.body(a.index).position_m + a.r_BoP_B;
  const Eigen::Vector3d pb = v.body(b.index).position_m + b.r_BoP_B;
  if ((pa - pb).norm() > 1e-9 * std::max({1.0, pa.norm(), pb.norm()})) {
    throw std::invalid_argument(fmt::format(
        "bushing '{}': the two ends are different points ({}, {}, {}) and ({}, {}, {}) m", name,
        pa.x(), pa.y(), pa.z(), pb.x(), pb.y(), pb.z()));
  }
}

int BodyOf(const Attachment& a) { return a.kind == Attachment::Kind::kBody ? a.index : -1; }

// The relative motion w = [d_B − d_A; θ_B − θ_A] in the track frame and its Jacobians.
struct Relative6 {
  internal::PointCombination translation;
  Eigen::Matrix<double, 6, 1> w, wd;
  Eigen::MatrixXd jq, ju;   // 6 × n, 6 × m
};

Relative6 TrackFrameMotion(const Vehicle& v, const Attachment& a, const Attachment& b,
                           const ElementState& s, bool with_curvature) {
  Relative6 r{internal::Relative(v.Motion(a, s, with_curvature), v.Motion(b, s, with_curvature)),
              {}, {}, {}, {}};
  const PointMotion ta = v.AngularMotion(BodyOf(a), s), tb = v.AngularMotion(BodyOf(b), s);
  r.w << r.translation.Displacement(), tb.d - ta.d;
  r.wd << r.translation.Velocity(), tb.v - ta.v;
  r.jq.resize(6, v.num_dofs());
  r.ju.resize(6, v.num_inputs());
  r.jq << r.translation.Jq(), tb.jq - ta.jq;
  r.ju << r.translation.Ju(), tb.ju - ta.ju;
  return r;
}

// kBodyA: e = R_Aᵀ (d_B − d_A) and E = ∂e/∂q = R_Aᵀ J + Σ_k (∂R_A/∂θ_k)ᵀ d A_A,k.
void ToBodyAxes(const Vehicle& v, const Attachment& a, const ElementState& s, Relative6* r) {
  if (BodyOf(a) < 0) return;
  const PointMotion ta = v.AngularMotion(BodyOf(a), s);
  const RotationDerivatives rot = BryantRotation(ta.d);
  const Eigen::Vector3d d = r->w.head<3>(), dv = r->wd.head<3>();
  Eigen::MatrixXd eq = rot.r.transpose() * r->jq.topRows<3>();
  Eigen::MatrixXd eu = rot.r.transpose() * r->ju.topRows<3>();
  Eigen::Vector3d rate = rot.r.transpose() * dv;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d column = rot.d[k].transpose() * d;
    eq += column * ta.jq.row(k);
    if (ta.ju.cols() > 0) eu += column * ta.ju.row(k);   // (no inputs: see vehicle_motion.cc)
    rate += column * ta.v[k];
  }
  r->w.head<3>() = rot.r.transpose() * d;
  r->wd.head<3>() = rate;
  r->jq.topRows<3>() = eq;
  r->ju.topRows<3>() = eu;
}

}  // namespace

Bushing::Bushing(std::string name, Attachment a, Attachment b, const Matrix6d& stiffness,
                 const Matrix6d& damping, ForceFrame frame)
    : name_(std::move(name)), a_(a), b_(b), k_(stiffness), c_(damping), frame_(frame) {
  CheckAttachment(name_, a_);
  CheckAttachment(name_, b_);
  CheckMatrix(name_, "stiffness", k_);
  CheckMatrix(name_, "damping", c_);
}

Eigen::Matrix<double, 6, 1> Bushing::Wrench(const Vehicle& vehicle, const ElementState& s) const {
  CheckSamePoint(vehicle, name_, a_, b_);
  Relative6 r = TrackFrameMotion(vehicle, a_, b_, s, false);
  if (frame_ == ForceFrame::kBodyA) ToBodyAxes(vehicle, a_, s, &r);
  return -k_ * r.w - c_ * r.wd;
}

void Bushing::AddForces(const Vehicle& vehicle, const ElementState& s, Eigen::VectorXd* f) const {
  CheckSamePoint(vehicle, name_, a_, b_);
  // Track-frame wrench by the force path without num_dofs-wide Jacobians
  // (sparse_point_motion.h): w = [d_B − d_A; θ_B − θ_A], Q = Σ ± J_qᵀ of each part.
  if (frame_ == ForceFrame::kTrack || BodyOf(a_) < 0) {
    SparsePointMotion pa, pb, ta, tb;
    if (SparseMotion(vehicle, a_, s, &pa) && SparseMotion(vehicle, b_, s, &pb)) {
      SparseAngularMotion(vehicle, BodyOf(a_), s, &ta);
      SparseAngularMotion(vehicle, BodyOf(b_), s, &tb);
      Eigen::Matrix<double, 6, 1> w, wd;
      w << pb.d - pa.d, tb.d - ta.d;
      wd << pb.v - pa.v, tb.v - ta.v;
      const Eigen::Matrix<double, 6, 1> wrench = -k_ * w - c_ * wd;
      const Eigen::Vector3d force = wrench.head<3>(), moment = wrench.tail<3>();
      pb.AddForce(force, 1.0, f);
      pa.AddForce(force, -1.0, f);
      tb.AddForce(moment, 1.0, f);
      ta.AddForce(moment, -1.0, f);
      return;
    }
  }
  Relative6 r = TrackFrameMotion(vehicle, a_, b_, s, false);
  if (frame_ == ForceFrame::kBodyA) ToBodyAxes(vehicle, a_, s, &r);
  *f += r.jq.transpose() * (-k_ * r.w - c_ * r.wd);
}

bool Bushing::AddJacobians(const Vehicle& vehicle, const ElementState& s,
                           ForceJacobians* jac) const {
  if (frame_ == ForceFrame::kBodyA && BodyOf(a_) >= 0) return false;
  CheckSamePoint(vehicle, name_, a_, b_);
  const Relative6 r = TrackFrameMotion(vehicle, a_, b_, s, true);
  const Eigen::Matrix<double, 6, 1> wrench = -k_ * r.w - c_ * r.wd;
  // −jᵀ K j etc. over the non-zero columns of the 6 × n Jacobians (AddTransposeProduct).
  const Eigen::MatrixXd kj = k_ * r.jq, cj = c_ * r.jq, ku = k_ * r.ju, cu = c_ * r.ju;
  internal::AddTransposeProduct(r.jq, kj, -1.0, &jac->dq);
  internal::AddTransposeProduct(r.jq, cj, -1.0, &jac->dqd);
  internal::AddTransposeProduct(r.jq, ku, -1.0, &jac->du);
  internal::AddTransposeProduct(r.jq, cu, -1.0, &jac->dud);
  Eigen::MatrixXd vq, vu;
  r.translation.VelocityGradients(&vq, &vu);
  if (!vq.isZero(0.0) || !vu.isZero(0.0)) {
    internal::AddTransposeProduct(r.jq, c_.leftCols<3>() * vq, -1.0, &jac->dq);
    internal::AddTransposeProduct(r.jq, c_.leftCols<3>() * vu, -1.0, &jac->du);
  }
  r.translation.AddGeometricJacobians(wrench.head<3>(), jac);
  return true;
}

}  // namespace railfreq::model
