// Independent checks of the general-vehicle stability analysis: the LATERAL preset's
// 15-DOF model against the same vehicle written as a general deck, two eigenvalue routes,
// the suspended wheelset's Routh–Hurwitz critical speed, and the blocked, undamped car
// body bounce against the hand 2-DOF solution.
#include "railfreq/studies/stability_study.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <set>

#include <gtest/gtest.h>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/linearize/linearize.h"
#include "railfreq/tsc/lateral/lateral_deck.h"
#include "railfreq/tsc/lateral/lateral_program.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "support/deck_error.h"
#include "support/suspended_wheelset.h"

namespace railfreq::studies {
namespace {

using Complex = std::complex<double>;

std::string Input(const std::string& rel) { return std::string(RAILFREQ_SOURCE_DIR) + "/inputs/" + rel; }

// Eigenvalues of the modes with |λ| above `floor`, sorted by (Im, Re).
std::vector<Complex> Eigenvalues(const analysis::ModesResult& r, double floor) {
  std::vector<Complex> out;
  for (const analysis::Mode& m : r.modes) {
    if (std::abs(m.eigenvalue) > floor) out.push_back(m.eigenvalue);
  }
  std::sort(out.begin(), out.end(), [](Complex a, Complex b) {
    if (std::abs(a.imag() - b.imag()) > 1e-9 * std::max(1.0, std::abs(a))) return a.imag() < b.imag();
    return a.real() < b.real();
  });
  return out;
}

double MaxAbs(const std::vector<Complex>& v) {
  double m = 0.0;
  for (Complex c : v) m = std::max(m, std::abs(c));
  return m;
}

// The same vehicle through two independent builders: the LATERAL preset (TSC Table 6-2
// coordinates, its own element layout) and the general deck of inputs/stability.
TEST(StabilityPresetTest, Lateral15DofModelEqualsTheGeneralDeck) {
  const tsc::LateralInputs lin = tsc::ReadLateralDeck(Input("lateral/tsc_sample_iopt1.deck"));
  const tsc::LateralModel lm = tsc::BuildLateralModel(lin);
  const linearize::LinearSystem lat = linearize::Linearize(lm.vehicle, linearize::LinearizeOptions::AtSpeed(lin.speed_mps));
  // Without gravity: the printed LATERAL equations have the wheelset's gravitational terms
  // (k_g, k_a, given in both decks) but no car-body or truck −W h roll terms (report eq. 6-14),
  // which the general deck's static equilibrium would add.
  general_vehicle::VehicleInputs gin = general_vehicle::ReadVehicleDeck(Input("stability/lateral_15dof.deck"));
  gin.static_equilibrium = false;
  const general_vehicle::GeneralVehicle gv = general_vehicle::BuildGeneralVehicle(gin);
  ASSERT_NEAR(gin.design_speed_mps, lin.speed_mps, 1e-12 * lin.speed_mps);
  const linearize::LinearSystem gen = general_vehicle::LinearSystemAt(gv, lin.speed_mps);
  ASSERT_EQ(gen.num_dofs(), 15);
  ASSERT_EQ(lat.num_dofs(), 15);
  const auto a = Eigenvalues(analysis::ComputeModes(lat), 0.0);
  const auto b = Eigenvalues(analysis::ComputeModes(gen), 0.0);
  ASSERT_EQ(a.size(), b.size());
  const double scale = MaxAbs(a);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(std::abs(a[i] - b[i]), 1e-9 * scale) << i << ": " << a[i] << " vs " << b[i];
  }
}

// kReduced (massless nodes as first-order states, standard eigenproblem) against kGeneralized
// (QZ on the descriptor pencil, M never inverted) on the full Manchester system.
TEST(StabilityPresetTest, TwoEigenRoutesAgreeOnTheManchesterVehicle) {
  const general_vehicle::GeneralVehicle gv = general_vehicle::BuildGeneralVehicle(general_vehicle::ReadVehicleDeck(Input("stability/manchester_vehicle1.deck")));
  const linearize::LinearSystem s = general_vehicle::LinearSystemAt(gv, 55.0);
  const analysis::ModesResult reduced = analysis::ComputeModes(s, analysis::EigenMethod::kReduced);
  const analysis::ModesResult qz = analysis::ComputeModes(s, analysis::EigenMethod::kGeneralized);
  ASSERT_TRUE(reduced.ok()) << reduced.message;
  ASSERT_TRUE(qz.ok()) << qz.message;
  // Zero roots (free drift, wheelset rotation) are round-off in both routes: leave them out.
  const auto a = Eigenvalues(reduced, 1e-3), b = Eigenvalues(qz, 1e-3);
  ASSERT_EQ(a.size(), b.size());
  const double scale = MaxAbs(a);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(std::abs(a[i] - b[i]), 1e-8 * scale) << i << ": " << a[i] << " vs " << b[i];
  }
}

TEST(StabilityPresetTest, SuspendedWheelsetDeckFindsTheHurwitzCriticalSpeed) {
  const StabilityRun run = RunStability(general_vehicle::ReadVehicleDeck(Input("stability/suspended_wheelset.deck")), {});
  ASSERT_TRUE(run.critical.has_value());
  ASSERT_TRUE(run.critical->found()) << run.critical->message;
  const double v_hurwitz = testing::suspended_wheelset::HurwitzCriticalSpeed();
  EXPECT_NEAR(run.critical->critical_speed_mps, v_hurwitz, 1e-3 * v_hurwitz);   // 0.1 %
  EXPECT_NEAR(run.critical->critical_speed_mps, v_hurwitz, 0.01);               // the tolerance
  EXPECT_EQ(run.critical_label, "wheelset 1 kinematic (hunting)");
}

// A vehicle with contact and no SPEED card: reported where a missing card is, at the last
// line of the deck (as the schema's "missing required card"), not at line 1.
TEST(StabilityPresetTest, NoDesignSpeedIsReportedAtTheEndOfTheDeck) {
  const std::string deck = "UNITS SI\nCRITICAL 10 120 1\n" + testing::suspended_wheelset::DeckCards();
  EXPECT_EQ(testing::DeckErrorOf([&] { RunStability(general_vehicle::ParseVehicleDeck(deck, "w.deck"), {}); }),
            "w.deck:6:1: error: SPEED: no design speed: give a SPEED card or --speed");
}

// Wheelsets blocked, dampers removed: the in-phase bounce of the car body (32 t on 4 air
// springs) and the two frames (2 × 2615 kg on 8 primary springs) is a 2-DOF chain,
//   det([k2, −k2; −k2, k1 + k2] − ω² diag(m2, m1)) = 0,
// decoupled from pitch by the front–rear symmetry; the series-damper springs carry nothing.
TEST(StabilityPresetTest, BlockedUndampedBounceEqualsTheHand2DofChain) {
  StabilityOptions o;
  o.block_wheelsets = true;
  o.undamped = true;
  const StabilityRun run = RunStability(general_vehicle::ReadVehicleDeck(Input("stability/manchester_vehicle1.deck")), o);
  EXPECT_EQ(run.system.num_dofs(), 42 - 24);
  const double m2 = 32000.0, m1 = 2 * 2615.0, k2 = 4 * 430e3, k1 = 8 * 1.22e6;
  const double a = m1 * m2, b = -(m2 * (k1 + k2) + m1 * k2), c = k1 * k2;
  const double w_low = std::sqrt((-b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
  const double w_high = std::sqrt((-b + std::sqrt(b * b - 4 * a * c)) / (2 * a));
  std::set<std::string> labels;
  bool car = false, bogie = false;
  for (const LabelledMode& m : run.design.modes) {
    labels.insert(m.label);
    EXPECT_EQ(m.mode.damping_ratio, std::clamp(m.mode.damping_ratio, -1e-9, 1e-9)) << m.label;
    if (m.label == "car body bounce") {
      car = true;
      EXPECT_NEAR(m.mode.natural_frequency_hz, w_low / (2 * M_PI), 1e-9);
    }
    if (m.label == "bogie bounce, in phase") {
      bogie = true;
      EXPECT_NEAR(m.mode.natural_frequency_hz, w_high / (2 * M_PI), 1e-9);
    }
  }
  EXPECT_TRUE(car);
  EXPECT_TRUE(bogie);
  for (const char* l : {"car body lower sway", "car body upper sway", "car body yaw",
                        "car body pitch", "bogie yaw, in phase", "bogie yaw, out of phase"}) {
    EXPECT_TRUE(labels.count(l)) << l;
  }
  EXPECT_TRUE(run.design.real_roots.empty());
  EXPECT_FALSE(run.critical.has_value());
}

}  // namespace
}  // namespace railfreq::studies
