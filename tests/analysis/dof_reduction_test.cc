#include "railfreq/analysis/dof_reduction.h"

#include <cmath>

#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/core/numerical_error.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/model/linear_spring_damper.h"
#include "railfreq/model/series_spring_damper.h"
#include "railfreq/model/vehicle.h"
#include "support/compare_matrices.h"

namespace railfreq::analysis {
namespace {

using model::Attachment;
using model::Axis;

// Two masses in a chain: ground –k1– m1 –k2– m2, plus a series damper m1 –(ks, c)– m2.
model::Vehicle Chain(double k1, double k2, double ks, double c) {
  model::Vehicle v;
  const int a = v.AddRigidBody("a", 10.0, {1, 1, 1}, {0, 0, 0}, {Axis::kZ});
  const int b = v.AddRigidBody("b", 2.0, {1, 1, 1}, {0, 0, 1}, {Axis::kZ});
  v.AddElement(std::make_shared<model::LinearSpringDamper>(model::LinearSpringDamper::Vertical(
      "k1", Attachment::Ground(), Attachment::BodyPoint(a, {0, 0, 0}), k1, 0.0)));
  v.AddElement(std::make_shared<model::LinearSpringDamper>(model::LinearSpringDamper::Vertical(
      "k2", Attachment::BodyPoint(a, {0, 0, 0}), Attachment::BodyPoint(b, {0, 0, 0}), k2, 0.0)));
  model::AddSeriesSpringDamper(&v, "d", Attachment::BodyPoint(a, {0, 0, 0}),
                               Attachment::BodyPoint(b, {0, 0, 0}), Axis::kZ, ks, c);
  return v;
}

TEST(DofReductionTest, RemoveDofsDeletesRowsAndColumns) {
  const linearize::LinearSystem s = linearize::Linearize(Chain(100.0, 50.0, 30.0, 4.0), linearize::LinearizeOptions::AtSpeed(1.0));
  const linearize::LinearSystem r = RemoveDofs(s, {0});
  ASSERT_EQ(r.num_dofs(), s.num_dofs() - 1);
  EXPECT_EQ(r.dof_names[0], s.dof_names[1]);
  EXPECT_TRUE(testing::CompareMatrices(r.K, s.K.bottomRightCorner(2, 2), testing::kRoundoffTol));
  EXPECT_TRUE(testing::CompareMatrices(r.C, s.C.bottomRightCorner(2, 2), testing::kRoundoffTol));
  EXPECT_THROW(RemoveDofs(s, {7}), std::out_of_range);
}

// Without damping, the series element carries no force: the natural frequencies are those
// of the two-mass chain with k1, k2 alone (closed form of the 2×2 problem).
TEST(DofReductionTest, WithoutDampingEqualsTheChainWithoutTheSeriesElement) {
  const double k1 = 100.0, k2 = 50.0, m1 = 10.0, m2 = 2.0;
  const linearize::LinearSystem s = linearize::Linearize(Chain(k1, k2, 30.0, 4.0), linearize::LinearizeOptions::AtSpeed(1.0));
  ASSERT_EQ(MasslessDofs(s).size(), 1u);
  const UndampedSystem undamped = WithoutDamping(s);
  ASSERT_EQ(undamped.status, core::SolveStatus::kSuccess) << undamped.message;
  const linearize::LinearSystem& u = undamped.system;
  ASSERT_EQ(u.num_dofs(), 2);
  EXPECT_TRUE(u.C.isZero(0.0));
  Eigen::Matrix2d k;
  k << k1 + k2, -k2, -k2, k2;
  EXPECT_TRUE(testing::CompareMatrices(u.K, k, testing::kTightTol));
  // ω² roots of det(K − ω² M) = 0.
  const double a = m1 * m2, b = -(m1 * k2 + m2 * (k1 + k2)), c = k1 * k2;
  const double w1 = std::sqrt((-b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
  const double w2 = std::sqrt((-b + std::sqrt(b * b - 4 * a * c)) / (2 * a));
  const ModesResult modes = ComputeModes(u);
  ASSERT_TRUE(modes.ok());
  ASSERT_EQ(modes.modes.size(), 2u);
  EXPECT_NEAR(modes.modes[0].natural_frequency_hz, w1 / (2 * M_PI), 1e-9);
  EXPECT_NEAR(modes.modes[1].natural_frequency_hz, w2 / (2 * M_PI), 1e-9);
  EXPECT_NEAR(modes.modes[0].damping_ratio, 0.0, 1e-12);
}

TEST(DofReductionTest, WithoutDampingReportsANodeHeldOnlyByDampers) {
  model::Vehicle v;
  const int a = v.AddRigidBody("a", 1.0, {1, 1, 1}, {0, 0, 0}, {Axis::kZ});
  const int node = v.AddInternalNode("n", Axis::kZ);
  v.AddElement(std::make_shared<model::LinearSpringDamper>(model::LinearSpringDamper::Vertical(
      "c", Attachment::BodyPoint(a, {0, 0, 0}), Attachment::InternalNode(node, Axis::kZ), 0.0,
      2.0)));
  v.AddElement(std::make_shared<model::LinearSpringDamper>(model::LinearSpringDamper::Vertical(
      "k", Attachment::Ground(), Attachment::BodyPoint(a, {0, 0, 0}), 5.0, 0.0)));
  const linearize::LinearSystem s = linearize::Linearize(v, linearize::LinearizeOptions::AtSpeed(1.0));
  const UndampedSystem u = WithoutDamping(s);
  EXPECT_EQ(u.status, core::SolveStatus::kSingular);
  EXPECT_NE(u.message.find("'n'"), std::string::npos) << u.message;
  EXPECT_EQ(u.system.num_dofs(), 0);
}

}  // namespace
}  // namespace railfreq::analysis
