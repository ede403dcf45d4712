#include "railfreq/sweep/parameter_range.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace railfreq::sweep {
namespace {

/// what() of the std::invalid_argument that `f` throws, or "<no error>".
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no error>";
}

std::string RangeError(const std::string& name, const std::string& range) {
  return ErrorOf([&]() { ParseRange(name, range); });
}

TEST(ParameterRangeTest, LinearRangeIncludesBothEnds) {
  const ParameterRange p = ParseRange("K1", "0:1:5");
  EXPECT_EQ(p.name, "K1");
  EXPECT_EQ(p.spacing, Spacing::kLinear);
  EXPECT_EQ(p.values, (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(p.texts, (std::vector<std::string>{"0", "0.25", "0.5", "0.75", "1"}));
}

TEST(ParameterRangeTest, GeneratedValuesAreFreeOfRoundOffAndRoundTrip) {
  const ParameterRange p = ParseRange("c", "0.1:0.5:5");
  EXPECT_EQ(p.texts, (std::vector<std::string>{"0.1", "0.2", "0.3", "0.4", "0.5"}));
  for (std::size_t k = 0; k < p.values.size(); ++k) {
    EXPECT_EQ(std::stod(p.texts[k]), p.values[k]) << k;   // the deck reads what we plot
  }
  const ParameterRange d = ParseRange("d", "10:0:3");   // decreasing
  EXPECT_EQ(d.values, (std::vector<double>{10, 5, 0}));
  const ParameterRange neg = ParseRange("d", "-1:1:3");
  EXPECT_EQ(neg.values, (std::vector<double>{-1, 0, 1}));
}

TEST(ParameterRangeTest, LogRangeIsGeometricWithExactEnds) {
  const ParameterRange p = ParseRange("kpy", "1e3:1e6:4:log");
  EXPECT_EQ(p.spacing, Spacing::kLog);
  EXPECT_EQ(p.values, (std::vector<double>{1e3, 1e4, 1e5, 1e6}));
  EXPECT_EQ(p.texts, (std::vector<std::string>{"1000", "10000", "100000", "1000000"}));
  const ParameterRange q = ParseRange("x", "1:2:5:LOG");
  ASSERT_EQ(q.values.size(), 5u);
  EXPECT_EQ(q.values.front(), 1.0);
  EXPECT_EQ(q.values.back(), 2.0);
  for (std::size_t k = 1; k < q.values.size(); ++k) {
    EXPECT_NEAR(q.values[k] / q.values[k - 1], std::pow(2.0, 0.25), 1e-14);
  }
}

TEST(ParameterRangeTest, OneValueRangeNeedsEqualEnds) {
  EXPECT_EQ(ParseRange("a", "5:5:1").values, std::vector<double>{5});
  EXPECT_EQ(RangeError("a", "1:2:1"), "--param a=1:2:1: n = 1 needs a = b");
  EXPECT_EQ(RangeError("a", "2:2:3"), "--param a=2:2:3: a = b needs n = 1, got n = 3");
}

TEST(ParameterRangeTest, ListKeepsTheUsersTextForTheDeck) {
  const ParameterRange p = ParseRange("K2", "1.5D3, 2e3,2500");
  EXPECT_EQ(p.spacing, Spacing::kList);
  EXPECT_EQ(p.values, (std::vector<double>{1500, 2000, 2500}));
  EXPECT_EQ(p.texts, (std::vector<std::string>{"1.5D3", "2e3", "2500"}));
  EXPECT_EQ(ParseRange("K2", "7").values, std::vector<double>{7});   // a one-value list
}

TEST(ParameterRangeTest, ErrorsNameTheParameterAndTheText) {
  EXPECT_EQ(RangeError("K1", "1:x:5"), "--param K1=1:x:5: bad number 'x'");
  EXPECT_EQ(RangeError("K1", "1:1e999:5"), "--param K1=1:1e999:5: bad number '1e999'");
  EXPECT_EQ(RangeError("K1", "1,abc"), "--param K1=1,abc: bad number 'abc'");
  // Fuzzing (cli_values, 2026-12-21): 0:1e308:4 interpolated b k = 2e308 = inf. A value beyond
  // the deck's magnitude bound 1e100 is refused, in a range and in a list.
  EXPECT_EQ(RangeError("K1", "0:01e308:4"),
            "--param K1=0:01e308:4: 01e308 is beyond the limit of 1e+100 on the magnitude of a deck value");
  EXPECT_EQ(RangeError("K1", "1,-2e100"),
            "--param K1=1,-2e100: -2e100 is beyond the limit of 1e+100 on the magnitude of a deck value");
  EXPECT_EQ(ParseRange("K1", "0:1e100:3").values.back(), 1e100);
  EXPECT_EQ(RangeError("K1", "1:2:0"), "--param K1=1:2:0: number of values 0 is less than 1");
  EXPECT_EQ(RangeError("K1", "1:2:-3"), "--param K1=1:2:-3: number of values -3 is less than 1");
  EXPECT_EQ(RangeError("K1", "1:2:2.5"),
            "--param K1=1:2:2.5: bad number of values '2.5' (an integer)");
  EXPECT_EQ(RangeError("K1", "0:10:3:log"), "--param K1=0:10:3:log: a log range needs both ends > 0");
  EXPECT_EQ(RangeError("K1", "1:-10:3:log"),
            "--param K1=1:-10:3:log: a log range needs both ends > 0");
  EXPECT_EQ(RangeError("K1", ""), "--param K1=: empty list of values");
  EXPECT_EQ(RangeError("K1", "1,,2"), "--param K1=1,,2: empty entry in the list of values");
  EXPECT_EQ(RangeError("K1", "1,2,"), "--param K1=1,2,: empty entry in the list of values");
  EXPECT_EQ(RangeError("K1", "1:2"),
            "--param K1=1:2: expected a:b:n, a:b:n:log or a comma-separated list");
  EXPECT_EQ(RangeError("K1", "1:2:3:lin"), "--param K1=1:2:3:lin: expected 'log' after a:b:n, got 'lin'");
  EXPECT_EQ(RangeError("K1", "1,2,1"), "--param K1=1,2,1: value 1 appears twice (entries 1 and 3)");
  EXPECT_EQ(RangeError("2x", "1,2"),
            "--param 2x=1,2: invalid parameter name '2x' (a letter, then letters, digits or '_')");
}

TEST(ParameterRangeTest, ParseParameterSplitsNameAndRange) {
  const ParameterRange p = ParseParameter("yhat=0.001:0.003:3");
  EXPECT_EQ(p.name, "yhat");
  EXPECT_EQ(p.values.size(), 3u);
  EXPECT_EQ(ErrorOf([] { ParseParameter("yhat"); }),
            "--param yhat: expected NAME=RANGE (e.g. K1=1e5:1e6:10:log)");
  EXPECT_EQ(ErrorOf([] { ParseParameter("=1,2"); }),
            "--param =1,2: invalid parameter name '' (a letter, then letters, digits or '_')");
}

TEST(ParameterRangeTest, DuplicateNamesAreCaseInsensitive) {
  const std::vector<ParameterRange> ok{ParseRange("k1", "1,2"), ParseRange("k2", "1,2")};
  EXPECT_NO_THROW(CheckDistinctNames(ok));
  EXPECT_EQ(ErrorOf([] { CheckDistinctNames({ParseRange("k1", "1"), ParseRange("K1", "2")}); }),
            "--param: parameter 'K1' given twice (also as 'k1')");
  EXPECT_EQ(ErrorOf([] { CheckDistinctNames({ParseRange("k1", "1"), ParseRange("k1", "2")}); }),
            "--param: parameter 'k1' given twice");
}

TEST(ParameterRangeTest, SpacingNamesRoundTrip) {
  for (Spacing s : {Spacing::kLinear, Spacing::kLog, Spacing::kList}) {
    EXPECT_EQ(ParseSpacing(SpacingName(s)), s);
  }
  EXPECT_THROW(ParseSpacing("geometric"), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::sweep
