// The force path's SparsePointMotion against Vehicle::Motion / AngularMotion (the dense
// point Jacobians every Jacobian and the linear programs use), and the elements' force path
// (AddForces, which uses it) against their forces written out from the dense motions:
// Q = Σ ± J_qᵀ F with F from each element's own force law.
#include "railfreq/model/sparse_point_motion.h"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/model/axial_spring_damper.h"
#include "railfreq/model/bumpstop.h"
#include "railfreq/model/bushing.h"
#include "railfreq/model/dry_friction.h"
#include "railfreq/model/linear_spring_damper.h"
#include "railfreq/model/rotational_spring_damper.h"
#include "railfreq/model/tabulated_damper.h"
#include "railfreq/model/vehicle.h"
#include "support/compare_matrices.h"

namespace railfreq::model {
namespace {

using testing::CompareMatrices;
using testing::MatrixCompareType;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// The same sums in another order (a 3 × n product against a few column terms): round-off.
constexpr double kReorderTol = 1e-13;

const std::vector<Axis> kAllAxes{Axis::kX,    Axis::kY,     Axis::kZ,
                                 Axis::kRoll, Axis::kPitch, Axis::kYaw};

// Body a: six DOFs, two elastic modes, a static pose; b: y, z, yaw DOFs with roll and
// lateral motion prescribed by track inputs (gains ≠ 1); an internal node; a track input.
struct Rig {
  Vehicle v;
  int a = -1, b = -1, node = -1, lateral = -1, cross = -1, vertical = -1;
  std::vector<Attachment> points;
};

Rig MakeRig(int extra_modes = 0) {
  Rig r;
  r.a = r.v.AddRigidBody("a", 100.0, {10, 20, 30}, {1.0, 0.2, 0.4}, kAllAxes);
  r.b = r.v.AddRigidBody("b", 50.0, {5, 6, 7}, {-0.5, -0.3, 1.2}, {Axis::kY, Axis::kZ, Axis::kYaw});
  for (int m = 0; m < 2 + extra_modes; ++m) {
    r.v.AddMode(r.a, BodyMode{"w" + std::to_string(m), 10.0, 1e5, 10.0,
                              [m](double x) { return std::cos((m + 1) * x) + 0.1 * x; }});
  }
  r.lateral = r.v.AddTrackInput("lateral", 1.0, Axis::kY);
  r.cross = r.v.AddTrackInput("cross", 1.5, Axis::kRoll);
  r.vertical = r.v.AddTrackInput("vertical", 2.0, Axis::kZ);
  r.v.PrescribeAxis(r.b, Axis::kRoll, r.cross, 0.7);
  r.v.PrescribeAxis(r.b, Axis::kX, r.lateral, -1.3);
  r.node = r.v.AddInternalNode("node", Axis::kY);
  Eigen::Matrix<double, 6, 1> pose;
  pose << 0.01, -0.02, 0.03, 0.04, -0.05, 0.06;
  r.v.SetStaticPose(r.a, pose);
  r.points = {Attachment::Ground(),
              Attachment::BodyPoint(r.a, {0.7, -0.4, 0.9}),
              Attachment::BodyPoint(r.a, {0.0, 0.0, 0.0}),
              Attachment::BodyPoint(r.b, {-1.1, 0.5, 0.2}),
              Attachment::TrackInput(r.vertical),
              Attachment::InternalNode(r.node, Axis::kY)};
  return r;
}

struct State {
  Eigen::VectorXd q, qd, u, ud;
  ElementState Get() const { return {q, qd, u, ud, 30.0}; }
};

// A general state: angles of a few tenths of a radian, all rates non-zero.
State General(const Vehicle& v, double phase) {
  State s;
  const int n = v.num_dofs(), m = v.num_inputs();
  s.q.resize(n);
  s.qd.resize(n);
  for (int i = 0; i < n; ++i) {
    s.q[i] = 0.3 * std::sin(1.7 * i + phase);
    s.qd[i] = 2.0 * std::cos(0.9 * i + 2 * phase);
  }
  s.u.resize(m);
  s.ud.resize(m);
  for (int i = 0; i < m; ++i) {
    s.u[i] = 0.05 * std::sin(2.3 * i + phase);
    s.ud[i] = 0.4 * std::cos(1.1 * i + phase);
  }
  return s;
}

// J_qᵀ F as the sparse motion adds it (Q starts at zero).
Eigen::VectorXd SparseForce(const SparsePointMotion& p, const Eigen::Vector3d& f, int n) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  p.AddForce(f, 1.0, &q);
  return q;
}

TEST(SparsePointMotionTest, EqualsVehicleMotionAtGeneralStates) {
  const Rig r = MakeRig();
  const int n = r.v.num_dofs();
  const Eigen::Vector3d force(123.0, -45.0, 678.0);
  for (double phase : {0.0, 0.4, 1.9}) {
    const State st = General(r.v, phase);
    const ElementState s = st.Get();
    for (size_t k = 0; k < r.points.size(); ++k) {
      SparsePointMotion sp;
      ASSERT_TRUE(SparseMotion(r.v, r.points[k], s, &sp)) << k;
      const PointMotion dense = r.v.Motion(r.points[k], s, false);
      EXPECT_EQ(sp.d, dense.d) << "point " << k;   // the same operations: bit for bit
      EXPECT_TRUE(CompareMatrices(sp.v, dense.v, kReorderTol * (1.0 + dense.v.norm()),
                                  MatrixCompareType::kAbsolute)) << "point " << k;
      const Eigen::VectorXd expected = dense.jq.transpose() * force;
      EXPECT_TRUE(CompareMatrices(SparseForce(sp, force, n), expected,
                                  kReorderTol * (1.0 + expected.norm()),
                                  MatrixCompareType::kAbsolute)) << "point " << k;
    }
    for (int body : {-1, r.a, r.b}) {
      SparsePointMotion sp;
      ASSERT_TRUE(SparseAngularMotion(r.v, body, s, &sp));
      const PointMotion dense = r.v.AngularMotion(body, s);
      EXPECT_EQ(sp.d, dense.d) << "body " << body;
      EXPECT_EQ(sp.v, dense.v) << "body " << body;
      EXPECT_EQ(SparseForce(sp, force, n), Eigen::VectorXd(dense.jq.transpose() * force));
    }
  }
}

TEST(SparsePointMotionTest, MoreModesThanItHoldsIsRefused) {
  const Rig r = MakeRig(SparsePointMotion::kMaxColumns - 6 - 2 + 1);   // 11 modes on a
  const State st = General(r.v, 0.3);
  SparsePointMotion sp;
  EXPECT_FALSE(SparseMotion(r.v, r.points[1], st.Get(), &sp));
  EXPECT_TRUE(SparseMotion(r.v, r.points[3], st.Get(), &sp));   // b has no modes
  // The elements fall back to the dense motion: the same force as written out below.
  const LinearSpringDamper e("e", r.points[1], r.points[3], {1e5, 2e5, 3e5}, {1e3, 2e3, 3e3});
  Eigen::VectorXd f = Eigen::VectorXd::Zero(r.v.num_dofs());
  e.AddForces(r.v, st.Get(), &f);
  const PointMotion a = r.v.Motion(r.points[1], st.Get()), b = r.v.Motion(r.points[3], st.Get());
  const Eigen::Vector3d fb = -Eigen::Vector3d(1e5, 2e5, 3e5).cwiseProduct(b.d - a.d) -
                             Eigen::Vector3d(1e3, 2e3, 3e3).cwiseProduct(b.v - a.v);
  const Eigen::VectorXd expected = (b.jq - a.jq).transpose() * fb;
  EXPECT_TRUE(CompareMatrices(f, expected, 1e-12 * expected.norm(), MatrixCompareType::kAbsolute));
}

// Q of an element by its AddForces.
Eigen::VectorXd ElementForces(const ForceElement& e, const Vehicle& v, const ElementState& s) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(v.num_dofs());
  e.AddForces(v, s, &f);
  return f;
}

::testing::AssertionResult Same(const Eigen::VectorXd& got, const Eigen::VectorXd& expected) {
  return CompareMatrices(got, expected, kReorderTol * (1.0 + expected.norm()),
                         MatrixCompareType::kAbsolute);
}

TEST(SparsePointMotionTest, ElementForcePathEqualsTheDenseVirtualWork) {
  const Rig r = MakeRig();
  const Vehicle& v = r.v;
  const Attachment pa = r.points[1], pb = r.points[3], ground = r.points[0];
  const Eigen::Vector3d k(1e5, 2e5, 3e5), c(1e3, 2e3, 3e3);
  const LinearSpringDamper spring("spring", pa, pb, k, c);
  const LinearSpringDamper to_input("to_input", r.points[4], pb, k, c);
  const LinearSpringDamper to_node("to_node", pa, r.points[5], k, c);
  const RotationalSpringDamper torsion("torsion", r.a, r.b, k, c);
  Eigen::Matrix<double, 6, 6> kk, cc;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      kk(i, j) = 1e4 * std::cos(i - j) + (i == j ? 1e5 : 0.0);
      cc(i, j) = 1e2 * std::cos(2.0 * (i - j)) + (i == j ? 1e3 : 0.0);
    }
  }
  const Attachment shared_a = Attachment::BodyPoint(r.a, Eigen::Vector3d(0.2, 0.1, 0.3) - v.body(r.a).position_m);
  const Attachment shared_b = Attachment::BodyPoint(r.b, Eigen::Vector3d(0.2, 0.1, 0.3) - v.body(r.b).position_m);
  const Bushing bushing("bushing", shared_a, shared_b, kk, cc);
  const Bushing grounded("grounded", ground, shared_b, kk, cc, Bushing::ForceFrame::kBodyA);
  const AxialSpringDamper rod = AxialSpringDamper::BetweenPoints("rod", v, pa, pb, 2e5, 3e3);
  const AxialSpringDamper axial("axial", pa, pb, {0.3, -0.5, 0.8}, 2e5, 3e3);
  const Bumpstop bump("bump", pa, pb, Axis::kY, {0.0, 0.01, 0.05}, {0.0, 1e3, 5e4});
  const DryFriction friction("friction", pa, pb, {0.0, 1.0, 0.2}, 500.0, 0.01, 1e4);
  const TabulatedDamper damper("damper", pa, pb, {1.0, 0.0, 0.0}, {-1.0, 0.0, 2.0}, {-800.0, 0.0, 1000.0});
  for (double phase : {0.2, 1.1}) {
    const State st = General(v, phase);
    const ElementState s = st.Get();
    const PointMotion a = v.Motion(pa, s), b = v.Motion(pb, s);
    auto two_ends = [&](const PointMotion& x, const PointMotion& y, const Eigen::Vector3d& fy) {
      return Eigen::VectorXd((y.jq - x.jq).transpose() * fy);
    };
    auto law = [&](const PointMotion& x, const PointMotion& y) {
      return Eigen::Vector3d(-k.cwiseProduct(y.d - x.d) - c.cwiseProduct(y.v - x.v));
    };
    EXPECT_TRUE(Same(ElementForces(spring, v, s), two_ends(a, b, law(a, b))));
    const PointMotion in = v.Motion(r.points[4], s), node = v.Motion(r.points[5], s);
    EXPECT_TRUE(Same(ElementForces(to_input, v, s), two_ends(in, b, law(in, b))));
    EXPECT_TRUE(Same(ElementForces(to_node, v, s), two_ends(a, node, law(a, node))));
    const PointMotion ta = v.AngularMotion(r.a, s), tb = v.AngularMotion(r.b, s);
    EXPECT_TRUE(Same(ElementForces(torsion, v, s), two_ends(ta, tb, law(ta, tb))));
    // Bushings in track axes (a body-A frame keeps the dense path): Q = [J_B − J_A;
    // A_B − A_A]ᵀ w, the wrench w from Bushing::Wrench.
    for (const Bushing* e : {&bushing, &grounded}) {
      const Attachment& ea = e == &grounded ? ground : shared_a;
      const PointMotion ma = v.Motion(ea, s), mb = v.Motion(shared_b, s);
      const PointMotion aa = v.AngularMotion(e == &grounded ? -1 : r.a, s), ab = v.AngularMotion(r.b, s);
      const Vector6d w = e->Wrench(v, s);
      Eigen::MatrixXd j(6, v.num_dofs());
      j << mb.jq - ma.jq, ab.jq - aa.jq;
      EXPECT_TRUE(Same(ElementForces(*e, v, s), Eigen::VectorXd(j.transpose() * w))) << e->name();
    }
    // Line elements: f_B = −T n with T from each element's own law.
    const Eigen::Vector3d d = b.d - a.d, dv = b.v - a.v;
    const Eigen::Vector3d delta = (v.body(r.b).position_m + pb.r_BoP_B) -
                                  (v.body(r.a).position_m + pa.r_BoP_B) + d;
    const Eigen::Vector3d n_rod = delta.normalized();
    EXPECT_TRUE(Same(ElementForces(rod, v, s), two_ends(a, b, -rod.Tension(v, s) * n_rod)));
    EXPECT_TRUE(Same(ElementForces(axial, v, s), two_ends(a, b, -axial.Tension(v, s) * axial.direction())));
    const double s_y = d.y();
    const double t_bump = (s_y > 0 ? 1.0 : -1.0) * bump.Force(std::abs(s_y));
    EXPECT_TRUE(Same(ElementForces(bump, v, s), two_ends(a, b, -t_bump * Eigen::Vector3d::UnitY())));
    const Eigen::Vector3d nf = friction.direction();
    const double t_friction = friction.FrictionForce(nf.dot(dv)) + 1e4 * nf.dot(d);
    EXPECT_TRUE(Same(ElementForces(friction, v, s), two_ends(a, b, -t_friction * nf)));
    const Eigen::Vector3d nd = damper.direction();
    EXPECT_TRUE(Same(ElementForces(damper, v, s), two_ends(a, b, -damper.Force(nd.dot(dv)) * nd)));
  }
}

}  // namespace
}  // namespace railfreq::model
