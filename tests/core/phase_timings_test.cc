// PhaseTimings: accumulation per phase in first-recorded order, scoped timing against an
// independent clock reading, and timing of a phase that throws.
#include "railfreq/core/phase_timings.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace railfreq::core {
namespace {

TEST(PhaseTimingsTest, AccumulatesPerPhaseInFirstRecordedOrder) {
  PhaseTimings t;
  t.Add("setup", 0.25);
  t.Add("eigen", 1.0);
  t.Add("setup", 0.5);
  t.Add("output", -1.0);  // a negative duration (clock step) counts as 0
  ASSERT_EQ(t.phases().size(), 3u);
  EXPECT_EQ(t.phases()[0].first, "setup");
  EXPECT_EQ(t.phases()[1].first, "eigen");
  EXPECT_EQ(t.phases()[2].first, "output");
  EXPECT_DOUBLE_EQ(t.Seconds("setup"), 0.75);
  EXPECT_DOUBLE_EQ(t.Seconds("output"), 0.0);
  EXPECT_DOUBLE_EQ(t.Seconds("absent"), 0.0);
  EXPECT_DOUBLE_EQ(t.Sum(), 1.75);
}

TEST(PhaseTimingsTest, ScopedPhaseMeasuresAtLeastTheSleepAndAtMostTheOuterClock) {
  PhaseTimings t;
  const auto before = std::chrono::steady_clock::now();
  {
    ScopedPhase p(&t, "sleep");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double outer =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  EXPECT_GE(t.Seconds("sleep"), 0.020);
  EXPECT_LE(t.Seconds("sleep"), outer);
  // Stop() records once: the destructor after it adds nothing.
  {
    ScopedPhase p(&t, "once");
    p.Stop();
    const double first = t.Seconds("once");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    p.Stop();
    EXPECT_EQ(t.Seconds("once"), first);
  }
}

TEST(PhaseTimingsTest, TimeReturnsTheValueAndRecordsAPhaseThatThrows) {
  PhaseTimings t;
  EXPECT_EQ(t.Time("compute", [] { return 42; }), 42);
  EXPECT_EQ(t.phases().size(), 1u);
  EXPECT_THROW(t.Time("fails", []() -> int { throw std::runtime_error("x"); }),
               std::runtime_error);
  ASSERT_EQ(t.phases().size(), 2u);
  EXPECT_EQ(t.phases()[1].first, "fails");
}

}  // namespace
}  // namespace railfreq::core
