// psd::TabulatedRealisation against the harmonic sum it tabulates: at λ_min/40 the cubic
// Hermite error bound (2π h/λ_min)⁴/384 = 1.6e-6 of the amplitude of the shortest harmonic,
// i.e. ≤ 1.6e-6 × Σ a_k of the whole realisation; outside the table the sum itself.
#include "railfreq/psd/tabulated_realisation.h"

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "railfreq/psd/track_spectrum.h"

namespace railfreq::psd {
namespace {

TEST(TabulatedRealisationTest, HermiteTableMatchesTheHarmonicSumWithinItsBound) {
  TrackRealisationOptions o;
  o.min_wavelength_m = 1.0;
  o.max_wavelength_m = 100.0;
  o.num_harmonics = 500;
  o.seed = 3;
  const auto r = std::make_shared<const TrackRealisation>(Erri(true, Irregularity::kAlignment), o);
  const double lambda = r->realised_min_wavelength_m();
  const TabulatedRealisation t(r, -10.0, 500.0, lambda / 40.0);
  const double sum_a = r->amplitudes().sum();
  const double slope_scale = 2 * M_PI / lambda * sum_a;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> s_of(-10.0, 500.0);
  double worst_v = 0.0, worst_d = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double s = s_of(rng);
    double v = 0.0, d = 0.0;
    t.Evaluate(s, &v, &d);
    worst_v = std::max(worst_v, std::abs(v - r->Evaluate(s, 0)));
    worst_d = std::max(worst_d, std::abs(d - r->Evaluate(s, 1)));
  }
  EXPECT_LT(worst_v, 1.6e-6 * sum_a);
  // Slope: the derivative of the Hermite interpolant errs by at most (2π h/λ)³/(72√3)·(2π/λ)a.
  EXPECT_LT(worst_d, std::pow(2 * M_PI / 40.0, 3) / (72 * std::sqrt(3.0)) * slope_scale);
  // Outside the table: the sum itself, exactly.
  double v = 0.0, d = 0.0;
  t.Evaluate(600.0, &v, &d);
  EXPECT_EQ(v, r->Evaluate(600.0, 0));
  EXPECT_EQ(d, r->Evaluate(600.0, 1));
  EXPECT_THROW(TabulatedRealisation(r, 0.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(TabulatedRealisation(nullptr, 0.0, 1.0, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::psd
