#include "model/internal/point_combination.h"

#include <vector>

namespace railfreq::model::internal {

Eigen::Vector3d PointCombination::Displacement() const {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (const auto& [c, p] : terms_) d += c * p.d;
  return d;
}

Eigen::Vector3d PointCombination::Velocity() const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (const auto& [c, p] : terms_) v += c * p.v;
  return v;
}

Eigen::MatrixXd PointCombination::Jq() const {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, terms_.front().second.jq.cols());
  for (const auto& [c, p] : terms_) j += c * p.jq;
  return j;
}

Eigen::MatrixXd PointCombination::Ju() const {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, terms_.front().second.ju.cols());
  for (const auto& [c, p] : terms_) j += c * p.ju;
  return j;
}

void PointCombination::AddForce(const Eigen::Vector3d& f, Eigen::VectorXd* q) const {
  for (const auto& [c, p] : terms_) *q += c * (p.jq.transpose() * f);
}

void PointCombination::VelocityGradients(Eigen::MatrixXd* vq, Eigen::MatrixXd* vu) const {
  *vq = Eigen::MatrixXd::Zero(3, terms_.front().second.jq.cols());
  *vu = Eigen::MatrixXd::Zero(3, terms_.front().second.ju.cols());
  for (const auto& [c, p] : terms_) {
    if (p.curved && !p.theta_rate.isZero(0.0)) {
      *vq += c * p.VelocityGradientQ();
      *vu += c * p.VelocityGradientU();
    }
  }
}

namespace {

// The non-zero entries (angle k, column, value) of an angle map A (3 × n): a body's own
// rotation DOFs and prescribed inputs, so the contraction below costs O(nnz²), not O(n²).
struct Entry {
  int k;
  Eigen::Index col;
  double value;
};

std::vector<Entry> NonZeros(const Eigen::Matrix<double, 3, Eigen::Dynamic>& a) {
  std::vector<Entry> out;
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    for (int k = 0; k < 3; ++k) {
      if (a(k, c) != 0.0) out.push_back({k, c, a(k, c)});
    }
  }
  return out;
}

}  // namespace

void PointCombination::AddGeometricJacobians(const Eigen::Vector3d& f, ForceJacobians* jac) const {
  if (f.isZero(0.0)) return;
  for (const auto& [c, p] : terms_) {
    if (!p.curved) continue;
    const Eigen::Matrix3d h = c * p.Contract(f);
    const std::vector<Entry> q = NonZeros(p.aq), u = NonZeros(p.au);
    for (const Entry& a : q) {
      for (const Entry& b : q) jac->dq(a.col, b.col) += a.value * h(a.k, b.k) * b.value;
      for (const Entry& b : u) jac->du(a.col, b.col) += a.value * h(a.k, b.k) * b.value;
    }
  }
}

void PointCombination::AddJacobians(const Eigen::Vector3d& f, const Eigen::Matrix3d& kd,
                                    const Eigen::Matrix3d& kv, ForceJacobians* jac) const {
  const Eigen::MatrixXd j = Jq(), ju = Ju();
  if (!kd.isZero(0.0)) {
    AddTransposeProduct(j, kd * j, 1.0, &jac->dq);
    AddTransposeProduct(j, kd * ju, 1.0, &jac->du);
  }
  if (!kv.isZero(0.0)) {
    AddTransposeProduct(j, kv * j, 1.0, &jac->dqd);
    AddTransposeProduct(j, kv * ju, 1.0, &jac->dud);
    Eigen::MatrixXd vq, vu;
    VelocityGradients(&vq, &vu);
    if (!vq.isZero(0.0) || !vu.isZero(0.0)) {
      AddTransposeProduct(j, kv * vq, 1.0, &jac->dq);
      AddTransposeProduct(j, kv * vu, 1.0, &jac->du);
    }
  }
  AddGeometricJacobians(f, jac);
}

namespace {

std::vector<Eigen::Index> NonZeroColumns(const Eigen::MatrixXd& a) {
  std::vector<Eigen::Index> cols;
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    if (!a.col(c).isZero(0.0)) cols.push_back(c);
  }
  return cols;
}

}  // namespace

void AddTransposeProduct(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double scale,
                         Eigen::MatrixXd* m) {
  const std::vector<Eigen::Index> rows = NonZeroColumns(a), cols = NonZeroColumns(b);
  for (Eigen::Index c : cols) {
    for (Eigen::Index r : rows) (*m)(r, c) += scale * a.col(r).dot(b.col(c));
  }
}

PointCombination Relative(PointMotion a, PointMotion b) {
  PointCombination r;
  r.Add(1.0, std::move(b));
  r.Add(-1.0, std::move(a));
  return r;
}

}  // namespace railfreq::model::internal
