// Independent checks of program HALF: the rigid-foundation limit against the half car on
// rigid track solved by hand, vertical equilibrium (eq. 7-7) at every frequency, the
// quasi-static limit, and the deck's located errors.
#include "railfreq/tsc/half/half_program.h"

#include <cmath>
#include <complex>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "railfreq/tsc/full/full_program.h"
#include "railfreq/tsc/half/half_deck.h"
#include "support/deck_error.h"

namespace railfreq::tsc {
namespace {

using Complex = std::complex<double>;

std::string Deck(const std::string& name) {
  return std::string(RAILFREQ_SOURCE_DIR) + "/inputs/half/" + name;
}

// Half car on rigid track by hand: the equalizer sees v̄ = (v1 + v2)/2,
//   (K1 + iωC1 − ω²M1) y1 − (K1 + iωC1) y2 = 0,
//   −(K1 + iωC1) y1 + (K1 + iωC1 + K2 − ω²M2) y2 = K2 v̄.
TEST(HalfPresetTest, StiffFoundationReproducesTheRigidTrackHalfCar) {
  HalfInputs in = ReadHalfDeck(Deck("passenger_amfleet.deck"));
  in.foundation_stiffness_n_per_m2 = 1e20;   // G ~ β/(2K) ~ 1e-17 m/N: the rail barely moves
  const HalfRun run = RunHalf(in);
  const double m1 = in.half_body_mass_kg, m2 = in.truck_mass_kg, k1 = in.secondary_stiffness_n_per_m,
               k2 = in.primary_stiffness_n_per_m, c1 = run.model.secondary_damping_ns_per_m;
  const Eigen::MatrixXcd& q = run.response.vehicle.q;
  for (size_t k = 0; k < in.frequencies_hz.size(); k += 7) {
    const double f = in.frequencies_hz[k], w = 2 * M_PI * f;
    const Complex v2 = std::exp(Complex(0, -w * in.wheelbase_m / in.speed_mps));
    const Complex vbar = 0.5 * (1.0 + v2);
    const Complex s1(k1, w * c1);
    Eigen::Matrix2cd a;
    a << s1 - w * w * m1, -s1, -s1, s1 + k2 - w * w * m2;
    const Eigen::Vector2cd y = a.partialPivLu().solve(Eigen::Vector2cd(0.0, k2 * vbar));
    EXPECT_LT(std::abs(q(run.model.body, k) - y[0]), 1e-6 * std::abs(y[0]) + 1e-12) << f;
    EXPECT_LT(std::abs(q(run.model.trucks[0], k) - y[1]), 1e-6 * std::abs(y[1]) + 1e-12) << f;
    EXPECT_LT(std::abs(q(run.model.wheels[0], k) - 1.0), 1e-6) << f;
    EXPECT_LT(std::abs(q(run.model.wheels[1], k) - v2), 1e-6) << f;
  }
}

// Eq. 7-7: the two wheelset forces carry the whole vehicle's inertia, at any frequency and
// on the real (soft) track.
TEST(HalfPresetTest, WheelForcesBalanceTheVehicleInertia) {
  for (const char* name : {"passenger_amfleet.deck", "freight_hopper_100t.deck"}) {
    const HalfInputs in = ReadHalfDeck(Deck(name));
    const HalfRun run = RunHalf(in);
    const Eigen::MatrixXcd& q = run.response.vehicle.q;
    for (size_t k = 0; k < in.frequencies_hz.size(); ++k) {
      const double w = 2 * M_PI * in.frequencies_hz[k];
      const Complex inertia =
          -w * w * (in.half_body_mass_kg * q(run.model.body, k) + in.truck_mass_kg * q(run.model.trucks[0], k) +
                    in.wheelset_mass_kg * (q(run.model.wheels[0], k) + q(run.model.wheels[1], k)));
      const Complex forces = run.response.force(0, k) + run.response.force(1, k);
      EXPECT_LT(std::abs(forces - inertia), 1e-9 * std::abs(inertia) + 1e-9) << name << " " << k;
    }
  }
}

// Quasi-static limit: at a very low frequency (long wavelength at constant speed) the
// vehicle rides the rail rigidly, so F1 + F2 → −ω² (M1 + M2 + 2m) per unit v0.
TEST(HalfPresetTest, LowFrequencyForceIsTheRigidVehicleInertia) {
  HalfInputs in = ReadHalfDeck(Deck("freight_hopper_100t.deck"));
  in.frequencies_hz = {0.01};
  const HalfRun run = RunHalf(in);
  const double w = 2 * M_PI * 0.01;
  const double total = in.half_body_mass_kg + in.truck_mass_kg + 2 * in.wheelset_mass_kg;
  const Complex forces = run.response.force(0, 0) + run.response.force(1, 0);
  EXPECT_NEAR(forces.real() / (-w * w * total), 1.0, 1e-3);
}

TEST(HalfPresetTest, ClosedFormEqualsExactOverTheRun) {
  const HalfRun run = RunHalf(ReadHalfDeck(Deck("passenger_amfleet.deck")));
  EXPECT_LT(run.closed_form_max_relative_difference, 1e-9);
}

// The full-car extension on a very stiff foundation against program FULL (the foundation
// issue's rigid-track vertical model, built independently): FULL's k1/2 springs at each
// wheel act on the truck's bounce as HALF's equalized K2, its trucks' pitch does not reach
// the body, and its β is defined on the whole body: β_FULL = β_HALF sqrt(M1/(2 M1)).
TEST(HalfPresetTest, FullCarOnStiffTrackEqualsProgramFull) {
  HalfInputs in = ReadHalfDeck(Deck("passenger_amfleet_fullcar.deck"));
  in.foundation_stiffness_n_per_m2 = 1e20;
  const HalfRun run = RunHalf(in);
  FullInputs full;
  full.constant_speed = true;
  full.speed_mps = in.speed_mps;
  full.truck_wheelbase_m = in.wheelbase_m;
  full.vehicle_wheelbase_m = in.truck_centres_m;
  full.truck_mass_kg = in.truck_mass_kg;
  full.body_mass_kg = 2 * in.half_body_mass_kg;
  full.primary_stiffness_n_per_m = in.primary_stiffness_n_per_m;
  full.secondary_stiffness_n_per_m = in.secondary_stiffness_n_per_m;
  full.damping_ratios = {in.vehicle_damping_ratio / std::sqrt(2.0)};
  full.body_radius_of_gyration_m = in.body_radius_of_gyration_m;
  full.truck_pitch_inertia_kg_m2 = 100.0;
  full.truck_pitch_inertia_given = true;
  full.gravity_mps2 = in.gravity_mps2;
  full.frequencies_hz = in.frequencies_hz;
  const FullRun fr = RunFull(full);
  const FullCase& c = fr.cases.at(0);
  const FullModel fm = BuildFullModel(full, full.damping_ratios[0]);
  const Eigen::MatrixXcd& q = run.response.vehicle.q;
  for (size_t k = 0; k < in.frequencies_hz.size(); ++k) {
    const Complex zf = c.q_track(fm.car_z, k), pf = c.q_track(fm.car_pitch, k);
    EXPECT_LT(std::abs(q(run.model.body, k) - zf), 1e-6 * std::abs(zf) + 1e-9) << k;
    EXPECT_LT(std::abs(q(run.model.pitch, k) - pf), 1e-6 * std::abs(pf) + 1e-9) << k;
    for (int t = 0; t < 2; ++t) {
      const Complex tf = c.q_track(fm.truck_z[t], k);
      EXPECT_LT(std::abs(q(run.model.trucks[t], k) - tf), 1e-6 * std::abs(tf) + 1e-9) << k;
    }
  }
}

TEST(HalfPresetTest, FullCarForcesBalanceTheInertiaOnTheSoftTrack) {
  const HalfInputs in = ReadHalfDeck(Deck("passenger_amfleet_fullcar.deck"));
  const HalfRun run = RunHalf(in);
  ASSERT_EQ(run.model.wheels.size(), 4u);
  const Eigen::MatrixXcd& q = run.response.vehicle.q;
  for (size_t k = 0; k < in.frequencies_hz.size(); ++k) {
    const double w = 2 * M_PI * in.frequencies_hz[k];
    Complex inertia = 2 * in.half_body_mass_kg * q(run.model.body, k);
    for (int t : run.model.trucks) inertia += in.truck_mass_kg * q(t, k);
    for (int wdof : run.model.wheels) inertia += in.wheelset_mass_kg * q(wdof, k);
    inertia *= -w * w;
    const Complex forces = run.response.force.col(k).sum();
    EXPECT_LT(std::abs(forces - inertia), 1e-9 * std::abs(inertia) + 1e-9) << k;
  }
}

// The discrete-support FE track (TRACKMODEL 2) against the report's continuous foundation
// with the same static support stiffness (KPAD in series with KBALLAST = K·LT): below the
// sleeper and P2 dynamics (≤ 20 Hz) wheel–rail forces and wheel motions agree within 1 %.
TEST(HalfPresetTest, DiscreteSupportTrackMatchesTheContinuousFoundationAtLowFrequency) {
  const HalfRun discrete = RunHalf(ReadHalfDeck(Deck("passenger_amfleet_discrete.deck")));
  const HalfRun continuous = RunHalf(ReadHalfDeck(Deck("passenger_amfleet.deck")));
  const std::vector<double>& f = discrete.results.frequencies_hz;
  ASSERT_EQ(f, continuous.results.frequencies_hz);
  int checked = 0;
  for (size_t k = 0; k < f.size() && f[k] <= 20.0; ++k, ++checked) {
    for (int j = 0; j < 2; ++j) {
      const Complex a = discrete.response.force(j, k), b = continuous.response.force(j, k);
      EXPECT_LT(std::abs(a - b), 0.01 * std::abs(b)) << f[k];
      const Complex za = discrete.response.vehicle.q(discrete.model.wheels[j], k);
      const Complex zb = continuous.response.vehicle.q(continuous.model.wheels[j], k);
      EXPECT_LT(std::abs(za - zb), 0.01 * std::abs(zb)) << f[k];
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(HalfDeckTest, ErrorsAreLocated) {
  using testing::DeckErrorOf;
  const std::string base =
      "K 3000\nK1 4200\nK2 36000\nW1 41000\nW2 7000\nW 3500\nRHOT 132\nI 88.2\nE 30e6\nL 102\n"
      "BETA 0.1\nZETA 0.1\nWT 200\nLT 21\nFREQ 1 100 10\n";
  EXPECT_EQ(DeckErrorOf([&] { ParseHalfDeck(base, "h.deck"); }),
            "h.deck:15:1: error: V: missing required card (Velocity of car, mph): give V (IFV 2, "
            "constant speed) or LAMBDA (IFV 1, constant wavelength)");
  EXPECT_EQ(DeckErrorOf([&] { ParseHalfDeck(base + "V 80\nIFV 1\n", "h.deck"); }),
            "h.deck:17:5: error: IFV value: is 1 (wavelength) but the deck gives V, not LAMBDA");
  EXPECT_EQ(DeckErrorOf([&] { ParseHalfDeck("K -3\n" + base.substr(7) + "V 80\n", "h.deck"); }),
            "h.deck:1:3: error: K value: must be > 0, got -3");
}

}  // namespace
}  // namespace railfreq::tsc
