#include "railfreq/model/equalizer_spring_damper.h"

#include <memory>

#include <gtest/gtest.h>

#include "railfreq/linearize/linearize.h"
#include "railfreq/model/vehicle.h"
#include "support/compare_matrices.h"

namespace railfreq::model {
namespace {

using testing::CompareMatrices;
using testing::kFiniteDifferenceTol;
using testing::kRoundoffTol;

// A truck (z, pitch) over two wheelsets (z) and a track input under one of them: the
// equalizer acts between a truck point and the mean of the two wheelset centres.
Vehicle Truck(double k, double c) {
  Vehicle v;
  const int truck = v.AddRigidBody("truck", 2000.0, {1, 500, 1}, {0, 0, 0.8}, {Axis::kZ, Axis::kPitch});
  const int w1 = v.AddRigidBody("w1", 1500.0, {1, 1, 1}, {1.2, 0, 0.45}, {Axis::kZ});
  const int w2 = v.AddRigidBody("w2", 1500.0, {1, 1, 1}, {-1.2, 0, 0.45}, {Axis::kZ});
  const int in = v.AddTrackInput("rail", -1.2, Axis::kZ);
  v.AddElement(std::make_shared<EqualizerSpringDamper>(
      "eq", Attachment::BodyPoint(truck, {0.3, 0, 0}),
      std::vector<Attachment>{Attachment::BodyPoint(w1, {0, 0, 0}), Attachment::TrackInput(in)},
      std::vector<double>{0.5, 0.5}, Axis::kZ, k, c));
  (void)w2;
  return v;
}

TEST(EqualizerSpringDamperTest, AnalyticJacobianMatchesCentralDifferences) {
  const Vehicle v = Truck(3e6, 4e4);
  const Eigen::VectorXd q = Eigen::VectorXd::Random(v.num_dofs()) * 0.01;
  const Eigen::VectorXd qd = Eigen::VectorXd::Random(v.num_dofs()) * 0.1;
  const Eigen::VectorXd u = Eigen::VectorXd::Random(v.num_inputs()) * 0.01;
  const Eigen::VectorXd ud = Eigen::VectorXd::Random(v.num_inputs()) * 0.1;
  const ElementState s{q, qd, u, ud, 10.0};
  const auto& e = v.elements().front();
  ForceJacobians analytic = ForceJacobians::Zero(v.num_dofs(), v.num_inputs());
  ASSERT_TRUE(e->AddJacobians(v, s, &analytic));
  const ForceJacobians fd = linearize::FiniteDifferenceJacobians(v, e.get(), s);
  EXPECT_TRUE(CompareMatrices(analytic.dq, fd.dq, kFiniteDifferenceTol));
  EXPECT_TRUE(CompareMatrices(analytic.dqd, fd.dqd, kFiniteDifferenceTol));
  EXPECT_TRUE(CompareMatrices(analytic.du, fd.du, kFiniteDifferenceTol));
  EXPECT_TRUE(CompareMatrices(analytic.dud, fd.dud, kFiniteDifferenceTol));
}

// By hand: s = z_t − 0.3 θ_t − (z_1 + u)/2 (a point 0.3 m forward moves by z − 0.3θ);
// K = k JᵀJ with J = [1, −0.3, −0.5, 0] over (z_t, θ_t, z_1, z_2); Ku = −k Jᵀ(−0.5).
TEST(EqualizerSpringDamperTest, StiffnessByHandAndForcesBalance) {
  const double k = 3e6;
  const Vehicle v = Truck(k, 0.0);
  const linearize::LinearSystem s = linearize::Linearize(v, linearize::LinearizeOptions::AtSpeed(1.0));
  Eigen::RowVectorXd j(4);
  j << 1.0, -0.3, -0.5, 0.0;
  EXPECT_TRUE(CompareMatrices(s.K, k * j.transpose() * j, kRoundoffTol));
  Eigen::VectorXd ku(4);
  ku = -k * j.transpose() * (-0.5);
  EXPECT_TRUE(CompareMatrices(s.Ku, ku, kRoundoffTol));
  // The vertical forces sum to zero: z-DOF rows of K·q + Ku·u over (truck, w1) and the
  // share on the rail balance for any displacement.
  Eigen::VectorXd q(4);
  q << 0.01, 0.002, -0.004, 0.3;
  const double u = 0.003;
  const Eigen::VectorXd f = -(s.K * q) + s.Ku * u;
  const double spring = k * (j.dot(q) - 0.5 * u);
  EXPECT_NEAR(f[0] + f[2] + (+0.5 * spring), 0.0, 1e-9 * k);   // rail takes +w·(ks)
  EXPECT_EQ(f[3], 0.0);
}

TEST(EqualizerSpringDamperTest, RejectsBadArguments) {
  const std::vector<Attachment> two{Attachment::Ground(), Attachment::Ground()};
  EXPECT_THROW(EqualizerSpringDamper("e", Attachment::Ground(), {}, {}, Axis::kZ, 1, 0),
               std::invalid_argument);
  EXPECT_THROW(EqualizerSpringDamper("e", Attachment::Ground(), two, {0.5, 0.6}, Axis::kZ, 1, 0),
               std::invalid_argument);
  EXPECT_THROW(EqualizerSpringDamper("e", Attachment::Ground(), two, {1.5, -0.5}, Axis::kZ, 1, 0),
               std::invalid_argument);
  EXPECT_THROW(EqualizerSpringDamper("e", Attachment::Ground(), two, {0.5, 0.5}, Axis::kRoll, 1, 0),
               std::invalid_argument);
  EXPECT_THROW(EqualizerSpringDamper("e", Attachment::Ground(), two, {0.5, 0.5}, Axis::kZ, -1, 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::model
