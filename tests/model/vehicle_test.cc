#include "railfreq/model/vehicle.h"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/model/linear_spring_damper.h"
#include "support/compare_matrices.h"

namespace railfreq::model {
namespace {

using testing::CompareMatrices;
using testing::kRoundoffTol;

// ReplaceElement puts the new element in the old one's place (the forces are the new one's).
TEST(VehicleTest, ReplaceElementSwapsTheElementInPlace) {
  Vehicle v;
  const int b = v.AddRigidBody("b", 10.0, {1.0, 1.0, 1.0}, {0, 0, 0}, {Axis::kZ});
  auto spring = [&](double k) {
    return std::make_shared<LinearSpringDamper>(LinearSpringDamper::Vertical(
        "k", Attachment::Ground(), Attachment::BodyPoint(b, Eigen::Vector3d::Zero()), k, 0.0));
  };
  v.AddElement(spring(100.0));
  v.AddElement(spring(1.0));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.01), z = Eigen::VectorXd::Zero(1);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(0);
  v.ReplaceElement(0, spring(300.0));
  EXPECT_EQ(v.elements().size(), 2u);
  EXPECT_NEAR(v.Forces({q, z, u, u, 0.0})[0], -(300.0 + 1.0) * 0.01, 1e-12);
  EXPECT_THROW(v.ReplaceElement(2, spring(1.0)), std::out_of_range);
  EXPECT_THROW(v.ReplaceElement(0, nullptr), std::invalid_argument);
}

TEST(VehicleTest, DofsAndMassMatrix) {
  Vehicle v;
  const int car = v.AddRigidBody("car", 40000.0, {1, 2e6, 3}, {0, 0, 0}, {Axis::kZ, Axis::kPitch});
  BodyMode mode{"bend", 40000.0, 1e8, 0.0, [](double x) { return 1.0 + 0.1 * x; }};
  const int e = v.AddMode(car, mode);
  const int node = v.AddInternalNode("d.node", Axis::kZ);
  EXPECT_EQ(v.num_dofs(), 4);
  EXPECT_EQ(v.DofIndex("car.z"), 0);
  EXPECT_EQ(v.DofIndex("car.pitch"), 1);
  EXPECT_EQ(e, 2);
  EXPECT_EQ(node, 3);
  Eigen::Vector4d diag(40000.0, 2e6, 40000.0, 0.0);
  EXPECT_TRUE(CompareMatrices(v.MassMatrix(), Eigen::Matrix4d(diag.asDiagonal()), kRoundoffTol));
}

TEST(VehicleTest, PointKinematicsOfRigidAndModalMotion) {
  Vehicle v;
  const int car = v.AddRigidBody("car", 1.0, {1, 1, 1}, {0, 0, 0},
                                 {Axis::kY, Axis::kZ, Axis::kRoll, Axis::kPitch, Axis::kYaw});
  v.AddMode(car, {"bend", 1.0, 1.0, 0.0, [](double x) { return x * x; }});
  const Eigen::Vector3d r(2.0, 0.5, -0.25);
  const PointKinematics k = v.Kinematics(Attachment::BodyPoint(car, r));
  // d = t + θ × r + ẑ W(r_x) e, by hand for each DOF.
  const int y = v.DofIndex("car.y"), z = v.DofIndex("car.z"), roll = v.DofIndex("car.roll"),
            pitch = v.DofIndex("car.pitch"), yaw = v.DofIndex("car.yaw"),
            e = v.DofIndex("car.bend");
  EXPECT_EQ(k.Jq.col(y), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(k.Jq.col(z), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(k.Jq.col(roll), Eigen::Vector3d(0, -r.z(), r.y()));    // e_x × r
  EXPECT_EQ(k.Jq.col(pitch), Eigen::Vector3d(r.z(), 0, -r.x()));   // e_y × r
  EXPECT_EQ(k.Jq.col(yaw), Eigen::Vector3d(-r.y(), r.x(), 0));     // e_z × r
  EXPECT_EQ(k.Jq.col(e), Eigen::Vector3d(0, 0, 4.0));
}

TEST(VehicleTest, RejectsBadBodies) {
  Vehicle v;
  EXPECT_THROW(v.AddRigidBody("m", -1.0, {1, 1, 1}, {0, 0, 0}, {Axis::kZ}), std::invalid_argument);
  EXPECT_THROW(v.AddRigidBody("i", 1.0, {1, 0, 1}, {0, 0, 0}, {Axis::kPitch}), std::invalid_argument);
  EXPECT_THROW(v.AddRigidBody("r", 1.0, {1, 1, 1}, {0, 0, 0}, {Axis::kZ, Axis::kZ}),
               std::invalid_argument);
  const int b = v.AddRigidBody("ok", 1.0, {1, 1, 1}, {0, 0, 0}, {Axis::kZ});
  EXPECT_THROW(v.AddMode(b, {"m", 0.0, 1.0, 0.0, [](double) { return 1.0; }}), std::invalid_argument);
  EXPECT_THROW(v.DofIndex("nope"), std::out_of_range);
}

}  // namespace
}  // namespace railfreq::model

namespace railfreq::model {
namespace {

TEST(VehicleTest, PrescribedRollMovesBodyPointsThroughTheInput) {
  // A truck that rolls with the track cross-level θ (input): a point at height h
  // moves laterally by (θ x̂ × h ẑ)_y = −h θ, and its angular kinematics is θ.
  Vehicle v;
  const int t = v.AddRigidBody("truck", 1.0, {1, 1, 1}, {0, 0, 0}, {Axis::kY, Axis::kYaw});
  const int cross = v.AddTrackInput("cross", 0.0, Axis::kRoll);
  v.PrescribeAxis(t, Axis::kRoll, cross);
  const PointKinematics k = v.Kinematics(Attachment::BodyPoint(t, {0.0, 0.7, 0.5}));
  EXPECT_EQ(k.Ju.col(cross), Eigen::Vector3d(0.0, -0.5, 0.7));
  EXPECT_EQ(v.AngularKinematics(t).Ju.col(cross), Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_THROW(v.PrescribeAxis(t, Axis::kY, cross), std::invalid_argument);   // a DOF
  EXPECT_THROW(v.Kinematics(Attachment::TrackInput(cross)), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::model

namespace railfreq::model {
namespace {

using testing::CompareMatrices;
using testing::CompareRelative;
using testing::kRoundoffTol;

const std::vector<Axis> kAllAxes{Axis::kX,    Axis::kY,     Axis::kZ,
                                 Axis::kRoll, Axis::kPitch, Axis::kYaw};

TEST(VehicleTest, InertiaProductsFillTheRotationalBlockWithTheTensor) {
  Vehicle v;
  v.AddRigidBody("other", 10.0, {1, 2, 3}, {5, 0, 0}, {Axis::kZ});
  const int car = v.AddRigidBody("car", 4.0e4, {8.0e4, 1.6e6, 1.5e6}, {0, 0, 1.8}, kAllAxes);
  const Eigen::Vector3d products(-2.0e4, 3.0e4, -1.0e4);   // I_xy, I_xz, I_yz
  v.SetInertiaProducts(car, products);
  Eigen::Matrix3d tensor;
  tensor << 8.0e4, -2.0e4, 3.0e4,
            -2.0e4, 1.6e6, -1.0e4,
            3.0e4, -1.0e4, 1.5e6;
  EXPECT_TRUE(CompareMatrices(v.body(car).InertiaTensor(), tensor, kRoundoffTol));
  const Eigen::MatrixXd m = v.MassMatrix();
  const int roll = v.DofIndex("car.roll");
  EXPECT_TRUE(CompareMatrices(m.block(roll, roll, 3, 3), tensor, kRoundoffTol));
  // No translation–rotation coupling: the reference point is the centre of mass.
  EXPECT_TRUE(CompareMatrices(m.block(roll, v.DofIndex("car.x"), 3, 3), Eigen::Matrix3d::Zero(),
                              kRoundoffTol, testing::MatrixCompareType::kAbsolute));
  EXPECT_TRUE(CompareMatrices(m, m.transpose(), kRoundoffTol));
}

TEST(VehicleTest, KineticEnergyWithInertiaProductsEqualsQuadraticFormOfM) {
  // T = ½ m |ṫ|² + ½ ωᵀ I ω with ω = (roll, pitch, yaw rates), computed by hand from the
  // tensor entries, equals ½ q̇ᵀ M q̇.
  Vehicle v;
  const double mass = 2500.0;
  const Eigen::Vector3d diag(1200.0, 900.0, 1500.0), prod(-150.0, 80.0, 60.0);
  const int b = v.AddRigidBody("frame", mass, diag, {1.0, -0.2, 0.6}, kAllAxes);
  v.SetInertiaProducts(b, prod);
  Eigen::VectorXd qd(6);
  qd << 0.3, -0.1, 0.2, 0.05, -0.07, 0.11;
  const double wx = qd[3], wy = qd[4], wz = qd[5];
  const double t_hand =
      0.5 * mass * qd.head<3>().squaredNorm() +
      0.5 * (diag[0] * wx * wx + diag[1] * wy * wy + diag[2] * wz * wz) +
      prod[0] * wx * wy + prod[1] * wx * wz + prod[2] * wy * wz;
  EXPECT_TRUE(CompareRelative(0.5 * qd.dot(v.MassMatrix() * qd), t_hand, kRoundoffTol));
}

TEST(VehicleTest, InertiaProductsOfAnInactiveRotationAreDropped) {
  // Pitch blocked: only the roll–yaw product I_xz remains, between the active rotations.
  Vehicle v;
  const int b = v.AddRigidBody("b", 1.0, {10, 20, 30}, {0, 0, 0}, {Axis::kRoll, Axis::kYaw});
  v.SetInertiaProducts(b, {1.0, 2.0, 3.0});
  Eigen::Matrix2d expected;
  expected << 10, 2, 2, 30;
  EXPECT_TRUE(CompareMatrices(v.MassMatrix(), expected, kRoundoffTol));
}

TEST(VehicleTest, RejectsBadInertiaProducts) {
  Vehicle v;
  const int b = v.AddRigidBody("b", 1.0, {10, 20, 30}, {0, 0, 0}, kAllAxes);
  EXPECT_THROW(v.SetInertiaProducts(b, {std::nan(""), 0, 0}), std::invalid_argument);
  EXPECT_THROW(v.SetInertiaProducts(b, {0, std::numeric_limits<double>::infinity(), 0}),
               std::invalid_argument);
  // I_xy² > Ixx Iyy: the 2×2 minor is negative, the tensor indefinite.
  EXPECT_THROW(v.SetInertiaProducts(b, {15.0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(v.SetInertiaProducts(7, {0, 0, 0}), std::out_of_range);
  // The boundary I_xy² = Ixx Iyy (semi-definite, a line of mass) is accepted.
  EXPECT_NO_THROW(v.SetInertiaProducts(b, {std::sqrt(200.0), 0, 0}));
  // A rejected call leaves the body unchanged.
  EXPECT_THROW(v.SetInertiaProducts(b, {0, 0, 100.0}), std::invalid_argument);
  EXPECT_EQ(v.body(b).inertia_products_kg_m2[2], 0.0);
}

}  // namespace
}  // namespace railfreq::model
