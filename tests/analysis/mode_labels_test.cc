// Mode labels from hand-made shapes on a car body, two bogies and four wheelsets with a
// diagonal mass matrix (each shape is built so the expected label follows from the rules
// by hand: roll-centre sign, energy shares, phase signs), and the kinetic-energy shares
// against a hand computation with a non-diagonal mass matrix.
#include "railfreq/analysis/mode_labels.h"

#include <cmath>
#include <complex>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/model/dof.h"
#include "support/compare_matrices.h"

namespace railfreq::analysis {
namespace {

using model::Axis;
using testing::kRoundoffTol;
using Complex = std::complex<double>;

constexpr double kCarMass = 30000.0, kCarIxx = 40000.0, kCarIyy = 1.5e6, kCarIzz = 1.5e6;
constexpr double kBogieMass = 2600.0, kBogieIxx = 1500.0, kBogieIyy = 2000.0, kBogieIzz = 2500.0;
constexpr double kWheelsetMass = 1500.0, kWheelsetIzz = 900.0;

/// Car body (0), bogie 1 (1, front), bogie 2 (2), wheelsets 1..4 (3..6), and a massless
/// internal node (last DOF). DOFs: car y z roll pitch yaw; each bogie y z roll pitch yaw;
/// each wheelset y yaw.
class ModeLabelsTest : public ::testing::Test {
 protected:
  ModeLabelsTest() {
    info_.bodies = {
        {"car", BodyRole::kCarBody, 1, 0, 0.0, 1.8},
        {"bogie1.frame", BodyRole::kBogie, 1, 0, 9.0, 0.6},
        {"bogie2.frame", BodyRole::kBogie, 2, 0, -9.0, 0.6},
        {"ws1", BodyRole::kWheelset, 1, 1, 10.25, 0.46},
        {"ws2", BodyRole::kWheelset, 2, 1, 7.75, 0.46},
        {"ws3", BodyRole::kWheelset, 3, 2, -7.75, 0.46},
        {"ws4", BodyRole::kWheelset, 4, 2, -10.25, 0.46},
    };
    std::vector<double> diag;
    const auto add = [&](int body, Axis axis, double m) {
      index_[{body, axis}] = static_cast<int>(info_.dofs.size());
      info_.dofs.push_back({body, axis, true, ""});
      diag.push_back(m);
    };
    add(0, Axis::kY, kCarMass);
    add(0, Axis::kZ, kCarMass);
    add(0, Axis::kRoll, kCarIxx);
    add(0, Axis::kPitch, kCarIyy);
    add(0, Axis::kYaw, kCarIzz);
    for (int b = 1; b <= 2; ++b) {
      add(b, Axis::kY, kBogieMass);
      add(b, Axis::kZ, kBogieMass);
      add(b, Axis::kRoll, kBogieIxx);
      add(b, Axis::kPitch, kBogieIyy);
      add(b, Axis::kYaw, kBogieIzz);
    }
    for (int w = 3; w <= 6; ++w) {
      add(w, Axis::kY, kWheelsetMass);
      add(w, Axis::kYaw, kWheelsetIzz);
    }
    info_.dofs.push_back({-1, Axis::kY, false, "yaw_damper1.node"});
    diag.push_back(0.0);
    mass_ = Eigen::VectorXd::Map(diag.data(), static_cast<Eigen::Index>(diag.size())).asDiagonal();
  }

  /// A mode whose shape has the given components and zeros elsewhere.
  Mode Shape(const std::vector<std::pair<std::pair<int, Axis>, Complex>>& components) const {
    Mode mode;
    mode.eigenvalue = Complex(-0.5, 10.0);
    mode.shape = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(info_.dofs.size()));
    for (const auto& [key, value] : components) mode.shape(index_.at(key)) = value;
    return mode;
  }

  std::string Label(const std::vector<std::pair<std::pair<int, Axis>, Complex>>& components) const {
    return LabelMode(Shape(components), mass_, info_);
  }

  ModeLabeling info_;
  Eigen::MatrixXd mass_;
  std::map<std::pair<int, Axis>, int> index_;
};

constexpr int kCar = 0, kBogie1 = 1, kBogie2 = 2, kWs1 = 3, kWs2 = 4, kWs3 = 5, kWs4 = 6;

TEST_F(ModeLabelsTest, RollCentreAboveCentreOfMassIsUpperSway) {
  // y − hθ = 0 at h = y/θ = +1 m: the roll centre is 1 m above the CoM.
  const Mode mode = Shape({{{kCar, Axis::kY}, Complex(1.0, 0.0)}, {{kCar, Axis::kRoll}, Complex(1.0, 0.0)}});
  EXPECT_NEAR(RollCentreHeightAboveCom(mode, info_, kCar), 1.0, kRoundoffTol);
  EXPECT_EQ(LabelMode(mode, mass_, info_), "car body upper sway");
}

TEST_F(ModeLabelsTest, RollCentreBelowCentreOfMassIsLowerSway) {
  // h = y/θ = −1 m; the complex factor common to both components does not matter.
  const Complex s = std::polar(0.7, 2.0);
  const Mode mode = Shape({{{kCar, Axis::kY}, s * 1.0}, {{kCar, Axis::kRoll}, s * -1.0}});
  EXPECT_NEAR(RollCentreHeightAboveCom(mode, info_, kCar), -1.0, kRoundoffTol);
  EXPECT_EQ(LabelMode(mode, mass_, info_), "car body lower sway");
}

TEST_F(ModeLabelsTest, SwayWithLittleRollKeepsTheRollCentreSign) {
  // Roll energy 40000·1e-4 = 4 J-units against 30000 lateral: still sway, h_rc = ±100 m.
  EXPECT_EQ(Label({{{kCar, Axis::kY}, 1.0}, {{kCar, Axis::kRoll}, 0.01}}), "car body upper sway");
  EXPECT_EQ(Label({{{kCar, Axis::kY}, 1.0}, {{kCar, Axis::kRoll}, -0.01}}), "car body lower sway");
  // No roll at all: plain lateral.
  EXPECT_EQ(Label({{{kCar, Axis::kY}, 1.0}}), "car body lateral");
}

TEST_F(ModeLabelsTest, RollAboutTheCentreOfMassIsRoll) {
  // Lateral energy 30000·0.01 = 300 < 5 % of 40300.
  EXPECT_EQ(Label({{{kCar, Axis::kRoll}, 1.0}, {{kCar, Axis::kY}, 0.1}}), "car body roll");
  EXPECT_EQ(Label({{{kCar, Axis::kRoll}, 1.0}}), "car body roll");
}

TEST_F(ModeLabelsTest, BouncePitchYaw) {
  EXPECT_EQ(Label({{{kCar, Axis::kZ}, 1.0}, {{kCar, Axis::kPitch}, 0.01}}), "car body bounce");
  // Pitch energy 1.5e6·0.01 = 15000 > bounce 30000·0.04 = 1200.
  EXPECT_EQ(Label({{{kCar, Axis::kPitch}, 0.1}, {{kCar, Axis::kZ}, 0.2}}), "car body pitch");
  EXPECT_EQ(Label({{{kCar, Axis::kYaw}, Complex(0.0, 0.1)}}), "car body yaw");
}

TEST_F(ModeLabelsTest, BogieYawInAndOutOfPhase) {
  EXPECT_EQ(Label({{{kBogie1, Axis::kYaw}, 1.0}, {{kBogie2, Axis::kYaw}, 1.0}}),
            "bogie yaw, in phase");
  EXPECT_EQ(Label({{{kBogie1, Axis::kYaw}, 1.0}, {{kBogie2, Axis::kYaw}, -0.9}}),
            "bogie yaw, out of phase");
  // Re(φa conj φb) = cos(2.5) < 0 although both are complex.
  EXPECT_EQ(Label({{{kBogie1, Axis::kYaw}, Complex(0.0, 1.0)},
                   {{kBogie2, Axis::kYaw}, Complex(0.0, 1.0) * std::polar(1.0, 2.5)}}),
            "bogie yaw, out of phase");
  // Bogie 2 holds 1/(1 + 0.2²) > 80 % of the bogies' energy.
  EXPECT_EQ(Label({{{kBogie1, Axis::kYaw}, 0.2}, {{kBogie2, Axis::kYaw}, 1.0}}), "bogie 2 yaw");
  EXPECT_EQ(Label({{{kBogie1, Axis::kZ}, 1.0}}), "bogie 1 bounce");
}

TEST_F(ModeLabelsTest, WheelsetKinematicOfOneWheelset) {
  EXPECT_EQ(Label({{{kWs3, Axis::kY}, 1.0}, {{kWs3, Axis::kYaw}, Complex(0.0, 0.3)},
                   {{kWs4, Axis::kY}, 0.1}}),
            "wheelset 3 kinematic (hunting)");
}

TEST_F(ModeLabelsTest, WheelsetKinematicOfOneBogiesPair) {
  // ws1 and ws2 share the energy (neither ≥ 80 %), both in bogie 1.
  EXPECT_EQ(Label({{{kWs1, Axis::kY}, 1.0}, {{kWs1, Axis::kYaw}, Complex(0.0, 0.5)},
                   {{kWs2, Axis::kY}, Complex(0.0, 0.9)}, {{kWs2, Axis::kYaw}, -0.4},
                   {{kWs3, Axis::kY}, 0.1}}),
            "bogie 1 wheelsets kinematic (hunting)");
}

TEST_F(ModeLabelsTest, WheelsetKinematicOfBothBogiesWithPhase) {
  // Front wheelsets of each bogie compared: ws1.y with ws3.y.
  EXPECT_EQ(Label({{{kWs1, Axis::kY}, 1.0}, {{kWs2, Axis::kY}, 0.8}, {{kWs3, Axis::kY}, 0.9},
                   {{kWs4, Axis::kY}, 0.7}}),
            "wheelsets kinematic (hunting), bogies in phase");
  EXPECT_EQ(Label({{{kWs1, Axis::kY}, 1.0}, {{kWs2, Axis::kY}, 0.8}, {{kWs3, Axis::kY}, -0.9},
                   {{kWs4, Axis::kY}, -0.7}}),
            "wheelsets kinematic (hunting), bogies out of phase");
}

TEST_F(ModeLabelsTest, OtherWheelsetMotionsAreNamedByAxis) {
  // The model has no vertical wheelset DOF: relabel ws2's yaw DOF as its z.
  ModeLabeling info = info_;
  info.dofs[index_.at({kWs2, Axis::kYaw})].axis = Axis::kZ;
  EXPECT_EQ(LabelMode(Shape({{{kWs2, Axis::kYaw}, 1.0}}), mass_, info), "wheelset 2 bounce");
  info.dofs[index_.at({kWs4, Axis::kYaw})].axis = Axis::kZ;
  EXPECT_EQ(LabelMode(Shape({{{kWs2, Axis::kYaw}, 1.0}, {{kWs4, Axis::kYaw}, 1.0}}), mass_, info),
            "wheelsets bounce");
}

TEST_F(ModeLabelsTest, MixedModeNamesTheSecondGroup) {
  // Car yaw 45 %, bogie yaw 35 % (in phase), wheelsets 20 %.
  const double car = std::sqrt(0.45 / kCarIzz), bogie = std::sqrt(0.35 / 2 / kBogieIzz),
               ws = std::sqrt(0.20 / 4 / kWheelsetMass);
  const Mode mode = Shape({{{kCar, Axis::kYaw}, car}, {{kBogie1, Axis::kYaw}, bogie},
                           {{kBogie2, Axis::kYaw}, bogie}, {{kWs1, Axis::kY}, ws},
                           {{kWs2, Axis::kY}, ws}, {{kWs3, Axis::kY}, ws}, {{kWs4, Axis::kY}, ws}});
  EXPECT_EQ(LabelMode(mode, mass_, info_), "car body yaw (with bogie yaw)");
  // With 55 % in the car body the bracket goes.
  const double car55 = std::sqrt(0.55 / kCarIzz), bogie25 = std::sqrt(0.25 / 2 / kBogieIzz);
  const Mode mode55 = Shape({{{kCar, Axis::kYaw}, car55}, {{kBogie1, Axis::kYaw}, bogie25},
                             {{kBogie2, Axis::kYaw}, bogie25}, {{kWs1, Axis::kY}, ws},
                             {{kWs2, Axis::kY}, ws}, {{kWs3, Axis::kY}, ws},
                             {{kWs4, Axis::kY}, ws}});
  EXPECT_EQ(LabelMode(mode55, mass_, info_), "car body yaw");
}

TEST_F(ModeLabelsTest, OtherBodiesAndFlexibleModes) {
  ModeLabeling info = info_;
  info.bodies[kBogie1].role = BodyRole::kOther;
  info.bodies[kBogie1].name = "motor";
  EXPECT_EQ(LabelMode(Shape({{{kBogie1, Axis::kPitch}, 1.0}}), mass_, info), "motor pitch");

  // The car's pitch DOF turned into its first modal coordinate.
  ModeLabeling flex = info_;
  flex.dofs[index_.at({kCar, Axis::kPitch})].rigid = false;
  EXPECT_EQ(LabelMode(Shape({{{kCar, Axis::kPitch}, 1.0}}), mass_, flex),
            "car body flexible mode 1");
}

TEST_F(ModeLabelsTest, OnlyMasslessMotionIsAFirstOrderState) {
  Mode mode = Shape({});
  mode.shape(mode.shape.size() - 1) = 1.0;
  EXPECT_EQ(LabelMode(mode, mass_, info_), "first-order state");
  for (const EnergyShare& e : KineticEnergyDistribution(mode, mass_, info_)) {
    EXPECT_EQ(e.share, 0.0);
  }
}

TEST_F(ModeLabelsTest, SharesSumToOneAndAreSortedDescending) {
  const Mode mode = Shape({{{kCar, Axis::kY}, Complex(0.3, 0.1)}, {{kBogie2, Axis::kYaw}, 0.5},
                           {{kWs4, Axis::kY}, Complex(0.0, -0.2)}});
  const std::vector<EnergyShare> shares = KineticEnergyDistribution(mode, mass_, info_);
  ASSERT_EQ(shares.size(), info_.dofs.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < shares.size(); ++i) {
    sum += shares[i].share;
    if (i > 0) {
      EXPECT_GE(shares[i - 1].share, shares[i].share);
    }
  }
  EXPECT_NEAR(sum, 1.0, kRoundoffTol);
  // Hand: 30000·0.1, 2500·0.25, 1500·0.04 = 3000, 625, 60.
  EXPECT_EQ(shares[0].body, "car");
  EXPECT_EQ(shares[0].axis, Axis::kY);
  EXPECT_NEAR(shares[0].share, 3000.0 / 3685.0, kRoundoffTol);
  EXPECT_EQ(shares[1].body, "bogie2.frame");
  EXPECT_EQ(shares[1].axis, Axis::kYaw);
  EXPECT_NEAR(shares[1].share, 625.0 / 3685.0, kRoundoffTol);
  EXPECT_EQ(shares[2].body, "ws4");
  EXPECT_NEAR(shares[2].share, 60.0 / 3685.0, kRoundoffTol);
}

// Robustness (issue 15 item 7): the two modes of a repeated root got one label (two "bogie
// yaw, in phase" at 45.42 Hz on the Manchester car). Two shapes of one eigenspace, both
// nearer in phase than opposite: the one nearer in phase keeps "in phase", the other is
// "out of phase"; shapes of a different root are left alone.
TEST_F(ModeLabelsTest, ARepeatedRootPairGetsInAndOutOfPhase) {
  // (1, 0.7) and (1, 0.9 + 0.3i): both "in phase" alone; the cosines of their phase
  // differences are 1 and 0.9/|0.9 + 0.3i| = 0.95, so a stays "in phase".
  Mode a = Shape({{{kBogie1, Axis::kYaw}, 1.0}, {{kBogie2, Axis::kYaw}, 0.7}});
  Mode b = Shape({{{kBogie1, Axis::kYaw}, 1.0}, {{kBogie2, Axis::kYaw}, Complex(0.9, 0.3)}});
  ASSERT_EQ(LabelMode(a, mass_, info_), "bogie yaw, in phase");
  ASSERT_EQ(LabelMode(b, mass_, info_), "bogie yaw, in phase");
  EXPECT_EQ(LabelModes({b, a}, mass_, info_),
            (std::vector<std::string>{"bogie yaw, out of phase", "bogie yaw, in phase"}));
  Mode c = b;
  c.eigenvalue *= 1.01;   // another root: each keeps its own label
  EXPECT_EQ(LabelModes({a, c}, mass_, info_),
            (std::vector<std::string>{"bogie yaw, in phase", "bogie yaw, in phase"}));
}

// The zero roots of a car: rigid drift and free wheelset rotations span one eigenspace; the
// eigensolver returns mixtures, all labelled by the heaviest motion before (five "car body
// longitudinal"). Labelled on the eigenspace's eliminated basis, each names its own motion.
TEST_F(ModeLabelsTest, MixedShapesOfARepeatedRootAreLabelledOnTheirEliminatedBasis) {
  // Car energy 30000 against 2000·0.36 and 30000·0.09 against 2000: both "car body lateral".
  Mode drift_and_yaw = Shape({{{kCar, Axis::kY}, 1.0}, {{kBogie1, Axis::kPitch}, 0.6}});
  Mode yaw_and_drift = Shape({{{kCar, Axis::kY}, 0.3}, {{kBogie1, Axis::kPitch}, 1.0}});
  drift_and_yaw.eigenvalue = yaw_and_drift.eigenvalue = 0.0;
  ASSERT_EQ(LabelMode(drift_and_yaw, mass_, info_), "car body lateral");
  ASSERT_EQ(LabelMode(yaw_and_drift, mass_, info_), "car body lateral");
  EXPECT_EQ(LabelModes({drift_and_yaw, yaw_and_drift}, mass_, info_),
            (std::vector<std::string>{"car body lateral", "bogie 1 pitch"}));
  // One direction twice (a defective root): no basis to split, so numbered.
  EXPECT_EQ(LabelModes({drift_and_yaw, drift_and_yaw}, mass_, info_),
            (std::vector<std::string>{"car body lateral (1 of 2)", "car body lateral (2 of 2)"}));
}

TEST(ModeLabelsEnergyTest, SharesWithANonDiagonalMassMatrixMatchAHandComputation) {
  ModeLabeling info;
  info.bodies = {{"car", BodyRole::kCarBody, 1, 0, 0.0, 1.8}};
  info.dofs = {{0, Axis::kY, true, ""}, {0, Axis::kRoll, true, ""}, {-1, Axis::kY, false, "node"}};
  Eigen::MatrixXd mass(3, 3);
  mass << 2.0, 0.5, 0.0,
          0.5, 1.0, 0.0,
          0.0, 0.0, 0.0;
  Mode mode;
  mode.shape = Eigen::VectorXcd(3);
  mode.shape << Complex(1.0, 0.0), Complex(0.0, 1.0), Complex(0.3, 0.0);
  // M φ = (2 + 0.5i, 0.5 + i, 0); e1 = Re(1·(2 + 0.5i)) = 2, e2 = Re(−i·(0.5 + i)) = 1,
  // e3 = 0 (massless); φᴴ M φ = 3.
  const std::vector<EnergyShare> shares = KineticEnergyDistribution(mode, mass, info);
  ASSERT_EQ(shares.size(), 3u);
  EXPECT_EQ(shares[0].dof, 0);
  EXPECT_NEAR(shares[0].share, 2.0 / 3.0, kRoundoffTol);
  EXPECT_EQ(shares[1].dof, 1);
  EXPECT_EQ(shares[1].axis, Axis::kRoll);
  EXPECT_NEAR(shares[1].share, 1.0 / 3.0, kRoundoffTol);
  EXPECT_EQ(shares[2].dof, 2);
  EXPECT_EQ(shares[2].body, "node");
  EXPECT_FALSE(shares[2].rigid);
  EXPECT_EQ(shares[2].share, 0.0);
  EXPECT_NEAR(shares[0].share + shares[1].share + shares[2].share, 1.0, kRoundoffTol);
  // Independent route: the total is φᴴ M φ.
  EXPECT_NEAR((mode.shape.adjoint() * mass.cast<Complex>() * mode.shape)(0).real(), 3.0,
              kRoundoffTol);
}

TEST(ModeLabelsEnergyTest, SizeMismatchesThrow) {
  ModeLabeling info;
  info.bodies = {{"car", BodyRole::kCarBody, 1, 0, 0.0, 1.8}};
  info.dofs = {{0, Axis::kY, true, ""}, {0, Axis::kRoll, true, ""}};
  Mode mode;
  mode.shape = Eigen::VectorXcd::Ones(2);
  EXPECT_THROW(KineticEnergyDistribution(mode, Eigen::MatrixXd::Identity(3, 3), info),
               std::invalid_argument);
  EXPECT_THROW(LabelMode(mode, Eigen::MatrixXd::Identity(2, 3), info), std::invalid_argument);
  mode.shape = Eigen::VectorXcd::Ones(3);
  EXPECT_THROW(LabelMode(mode, Eigen::MatrixXd::Identity(3, 3), info), std::invalid_argument);
  info.dofs.push_back({4, Axis::kZ, true, ""});
  EXPECT_THROW(LabelMode(mode, Eigen::MatrixXd::Identity(3, 3), info), std::invalid_argument);
  EXPECT_THROW(RollCentreHeightAboveCom(mode, info, 0), std::invalid_argument);
}

TEST(ModeLabelsOrdinalTest, AssignOrdinalsFrontFirstAndNearestBogie) {
  std::vector<LabelBody> bodies = {
      {"car", BodyRole::kCarBody, 0, 0, 0.0, 1.8},     {"rear", BodyRole::kBogie, 0, 0, -9.0, 0.6},
      {"front", BodyRole::kBogie, 0, 0, 9.0, 0.6},     {"w_rr", BodyRole::kWheelset, 0, 0, -10.25, 0.46},
      {"w_ff", BodyRole::kWheelset, 0, 0, 10.25, 0.46}, {"w_fr", BodyRole::kWheelset, 0, 0, 7.75, 0.46},
  };
  AssignOrdinals(&bodies);
  EXPECT_EQ(bodies[0].ordinal, 1);
  EXPECT_EQ(bodies[1].ordinal, 2);
  EXPECT_EQ(bodies[2].ordinal, 1);
  EXPECT_EQ(bodies[3].ordinal, 3);
  EXPECT_EQ(bodies[3].bogie, 2);
  EXPECT_EQ(bodies[4].ordinal, 1);
  EXPECT_EQ(bodies[4].bogie, 1);
  EXPECT_EQ(bodies[5].ordinal, 2);
  EXPECT_EQ(bodies[5].bogie, 1);
}

TEST(ModeLabelsOrdinalTest, LabelDofsFromVehicleDofs) {
  const std::vector<model::Dof> dofs = {
      {"car.y", model::DofKind::kRigid, 0, Axis::kY, -1},
      {"car.mode1", model::DofKind::kModal, 0, Axis::kZ, 0},
      {"damper.node", model::DofKind::kInternalNode, -1, Axis::kY, -1},
  };
  const std::vector<LabelDof> out = LabelDofsFrom(dofs);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[0].rigid);
  EXPECT_EQ(out[0].axis, Axis::kY);
  EXPECT_FALSE(out[1].rigid);
  EXPECT_EQ(out[1].body, 0);
  EXPECT_FALSE(out[2].rigid);
  EXPECT_EQ(out[2].body, -1);
  EXPECT_EQ(out[2].name, "damper.node");
}

}  // namespace
}  // namespace railfreq::analysis
