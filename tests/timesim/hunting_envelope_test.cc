// The cycle envelope and the two ramp readings on signals whose envelope is known in closed
// form.
#include "railfreq/timesim/hunting_envelope.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace railfreq::timesim {
namespace {

// y = A(t) cos(2π f t) + offset sampled n times a period, with ln A(t) = ½ k (t − tc)²
// (the envelope of a mode whose σ = k (t − tc) crosses zero at tc).
struct Signal {
  std::vector<double> t, y;
};
Signal Parabolic(double f, double k, double tc, double duration, double offset, int per_period) {
  Signal s;
  const double dt = 1.0 / (per_period * f);
  for (double t = 0.0; t <= duration; t += dt) {
    s.t.push_back(t);
    s.y.push_back(1e-3 * std::exp(0.5 * k * (t - tc) * (t - tc)) * std::cos(2 * M_PI * f * t) + offset);
  }
  return s;
}

TEST(HuntingEnvelopeTest, CyclesOfASteadySinusoidHaveItsAmplitudeAndFrequency) {
  const Signal s = Parabolic(6.5, 0.0, 0.0, 3.0, 2e-3, 40);
  const auto cycles = CycleEnvelope(s.t, s.y, [](double t) { return 50.0 + t; });
  ASSERT_GE(cycles.size(), 17u);   // 19.5 periods; the first and last partial ones dropped
  for (const EnvelopeCycle& c : cycles) {
    EXPECT_NEAR(c.amplitude, 1e-3, 1e-3 * 3e-3);        // parabolic refinement at 40 samples/period
    EXPECT_NEAR(c.frequency_hz, 6.5, 6.5 * 1e-4);
    EXPECT_DOUBLE_EQ(c.speed_mps, 50.0 + c.time_s);
  }
}

TEST(HuntingEnvelopeTest, HysteresisIgnoresRippleOfAnotherMode) {
  // A 1 % ripple at 9× the frequency adds extra local extrema; each cycle is still counted once.
  Signal s = Parabolic(2.0, 0.0, 0.0, 5.0, 0.0, 200);
  for (size_t i = 0; i < s.t.size(); ++i) s.y[i] += 1e-5 * std::cos(2 * M_PI * 18.0 * s.t[i]);
  const auto cycles = CycleEnvelope(s.t, s.y, {});
  ASSERT_GE(cycles.size(), 8u);
  ASSERT_LE(cycles.size(), 10u);
  for (const EnvelopeCycle& c : cycles) EXPECT_NEAR(c.frequency_hz, 2.0, 0.05);
}

TEST(HuntingEnvelopeTest, EnvelopeMinimumIsWhereTheGrowthRateCrossesZero) {
  // σ(t) = k (t − tc): the closed-form minimum at tc. k = 0.4 /s² is the suspended wheelset's
  // dσ/dV = 0.37 /s per m/s at a 1 m/s² ramp. Half-sample phases: tc between samples.
  for (double tc : {6.0, 7.3337}) {
    const Signal s = Parabolic(7.6, 0.4, tc, 14.0, 0.0, 40);
    const auto cycles = CycleEnvelope(s.t, s.y, {});
    const auto t = EnvelopeMinimumTime(cycles);
    ASSERT_TRUE(t.has_value());
    // The parabola vertex of ln A_k = ½ k (t_k − tc)² + ln cosh-type cycle factors (even in σ):
    // error from sampling only.
    EXPECT_NEAR(*t, tc, 2e-3) << tc;
  }
}

TEST(HuntingEnvelopeTest, NoMinimumWhenTheEnvelopeOnlyDecays) {
  Signal s;
  for (double t = 0.0; t < 5.0; t += 0.005) s.t.push_back(t), s.y.push_back(std::exp(-t) * std::sin(10 * t));
  EXPECT_FALSE(EnvelopeMinimumTime(CycleEnvelope(s.t, s.y, {})).has_value());
}

TEST(HuntingEnvelopeTest, LastCycleAboveFindsWhereTheLimitCycleIsLost) {
  // Amplitude 5 mm until t = 3 s, then decaying at 2 /s: half of 5 mm is passed at
  // t = 3 + ln 2 / 2 = 3.347 s.
  Signal s;
  const double f = 5.0;
  for (double t = 0.0; t < 6.0; t += 1.0 / (40 * f)) {
    const double a = t < 3.0 ? 5e-3 : 5e-3 * std::exp(-2.0 * (t - 3.0));
    s.t.push_back(t);
    s.y.push_back(a * std::cos(2 * M_PI * f * t));
  }
  const auto cycles = CycleEnvelope(s.t, s.y, [](double t) { return 100.0 - t; });
  const auto last = LastCycleAbove(cycles, 5e-3, 0.5);
  ASSERT_TRUE(last.has_value());
  // The last cycle above half lies within one period before the crossing.
  EXPECT_LE(cycles[*last].time_s, 3.347 + 1e-9);
  EXPECT_GE(cycles[*last].time_s, 3.347 - 1.0 / f);
  EXPECT_LT(cycles[*last + 1].amplitude, 2.5e-3);
  // A limit cycle that persists: no loss.
  EXPECT_FALSE(LastCycleAbove(cycles, 5e-3, 0.0).has_value());
}

}  // namespace
}  // namespace railfreq::timesim
