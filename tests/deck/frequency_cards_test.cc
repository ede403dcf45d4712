// Frequency specification: NDF/IFREQ/DF/FL (our reading of IFREQ) and FREQ.
// Expected points are written from the spacing formulas (linear steps, powers of ratios).
#include "support/deck_error.h"
#include "railfreq/deck/frequency_cards.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "railfreq/deck/deck_error.h"
#include "railfreq/deck/reader.h"
#include "support/compare_matrices.h"

namespace railfreq::deck {
namespace {

using railfreq::testing::CompareMatrices;
using railfreq::testing::kRoundoffTol;

template <typename F>
std::string ErrorOf(F&& parse) {
  return testing::DeckErrorOf(std::forward<F>(parse));
}

Eigen::VectorXd AsVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

const Schema& FrequencySchema() {
  static const Schema schema = [] {
    Schema s;
    AddFrequencyCards(&s);
    s.Add("K1", "Spring", FieldType::kReal).Optional();
    return s;
  }();
  return schema;
}

std::vector<double> Frequencies(const std::string& text) {
  return ReadFrequencies(FrequencySchema().Validate(ParseDeck(text, "d")));
}

std::string FrequencyError(const std::string& text) {
  return ErrorOf([&] { Frequencies(text); });
}

TEST(DeckFrequencyCardsTest, LinearRangesShareTheirBoundary) {
  const std::vector<double> f = FrequencyPoints(
      {{1.0, 2.0, 3, FrequencySpacing::kLinear}, {2.0, 5.0, 4, FrequencySpacing::kLinear}});
  EXPECT_TRUE(CompareMatrices(AsVector(f),
                              (Eigen::VectorXd(6) << 1.0, 1.5, 2.0, 3.0, 4.0, 5.0).finished(),
                              kRoundoffTol));
}

TEST(DeckFrequencyCardsTest, LogarithmicRangeHasConstantRatio) {
  const std::vector<double> f = FrequencyPoints({{0.1, 100.0, 4, FrequencySpacing::kLogarithmic}});
  EXPECT_TRUE(CompareMatrices(AsVector(f),
                              (Eigen::VectorXd(4) << 0.1, 1.0, 10.0, 100.0).finished(),
                              kRoundoffTol));
  EXPECT_EQ(f.front(), 0.1);  // limits exact
  EXPECT_EQ(f.back(), 100.0);
}

TEST(DeckFrequencyCardsTest, DisjointRangesKeepBothBoundaries) {
  const std::vector<double> f = FrequencyPoints(
      {{1.0, 2.0, 2, FrequencySpacing::kLinear}, {3.0, 4.0, 2, FrequencySpacing::kLinear}});
  EXPECT_EQ(f, (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
}

TEST(DeckFrequencyCardsTest, MalformedRangesThrow) {
  EXPECT_THROW(FrequencyPoints({{1.0, 2.0, 1, FrequencySpacing::kLinear}}), std::invalid_argument);
  EXPECT_THROW(FrequencyPoints({{2.0, 1.0, 3, FrequencySpacing::kLinear}}), std::invalid_argument);
  EXPECT_THROW(FrequencyPoints({{1.0, 3.0, 3, FrequencySpacing::kLinear},
                                {2.0, 4.0, 3, FrequencySpacing::kLinear}}),
               std::invalid_argument);
}

TEST(DeckFrequencyCardsTest, ControlCardsIfreq1IsLinear) {
  // DF(1) = 3 over [0.5, 1], DF(2) = 5 over [1, 20]: 3 + 5 − 1 = 7 points.
  const std::vector<double> f = Frequencies("NDF 2\nIFREQ 1\nDF 3 5\nFL 0.5 1 20\n");
  EXPECT_TRUE(CompareMatrices(
      AsVector(f), (Eigen::VectorXd(7) << 0.5, 0.75, 1.0, 5.75, 10.5, 15.25, 20.0).finished(),
      kRoundoffTol));
}

TEST(DeckFrequencyCardsTest, ControlCardsIfreq2IsLogarithmic) {
  const std::vector<double> f = Frequencies("NDF 2\nIFREQ 2\nDF 3 5\nFL 0.5 1 20\n");
  const double r = std::pow(20.0, 0.25);
  EXPECT_TRUE(CompareMatrices(
      AsVector(f),
      (Eigen::VectorXd(7) << 0.5, 0.5 * std::sqrt(2.0), 1.0, r, r * r, r * r * r, 20.0)
          .finished(),
      kRoundoffTol));
}

TEST(DeckFrequencyCardsTest, FreqCard) {
  const std::vector<double> f = Frequencies("FREQ 1 100 3  100 1000 2  2000 4000 2\n");
  EXPECT_TRUE(CompareMatrices(
      AsVector(f), (Eigen::VectorXd(6) << 1.0, 10.0, 100.0, 1000.0, 2000.0, 4000.0).finished(),
      kRoundoffTol));
}

TEST(DeckFrequencyCardsTest, ExactlyOneSpecification) {
  EXPECT_EQ(FrequencyError("K1 1\n"),
            "d:1:1: error: FREQ: missing frequency specification: give FREQ f_low f_high n "
            "[...], or the cards NDF, IFREQ, DF and FL");
  EXPECT_EQ(FrequencyError("NDF 1\nIFREQ 1\nDF 3\nFL 1 2\nFREQ 1 2 3\n"),
            "d:5:1: error: FREQ: cannot be combined with NDF (given at d:1:1)");
  EXPECT_EQ(FrequencyError("FREQ 1 2 3\nFL 1 2\n"),
            "d:2:1: error: FL: cannot be combined with FREQ (given at d:1:1)");
}

TEST(DeckFrequencyCardsTest, ControlCardsGoTogether) {
  EXPECT_EQ(FrequencyError("NDF 1\nDF 3\nFL 1 2\n"),
            "d:3:1: error: IFREQ: missing required card (Frequency spacing in each range (1 "
            "linear, 2 logarithmic)): NDF, IFREQ, DF and FL go together (NDF is given)");
  EXPECT_EQ(FrequencyError("FL 1 2\nIFREQ 1\n"),
            "d:2:1: error: NDF: missing required card (Number of frequency ranges "
            "considered): NDF, IFREQ, DF and FL go together (FL is given)");
}

TEST(DeckFrequencyCardsTest, CountsFollowNdf) {
  EXPECT_EQ(FrequencyError("NDF 2\nIFREQ 1\nDF 3 5 7\nFL 1 2 3\n"),
            "d:3:8: error: DF value 3: expected NDF = 2 values, got 3");
  EXPECT_EQ(FrequencyError("NDF 2\nIFREQ 1\nDF 3\nFL 1 2 3\n"),
            "d:3:1: error: DF: expected NDF = 2 values, got 1");
  EXPECT_EQ(FrequencyError("NDF 2\nIFREQ 1\nDF 3 3\nFL 1 2\n"),
            "d:4:1: error: FL: expected NDF+1 = 3 values, got 2");
}

TEST(DeckFrequencyCardsTest, RangeValueErrors) {
  // Zero (or one) points in a range, limits not increasing, zero frequency.
  EXPECT_EQ(FrequencyError("NDF 1\nIFREQ 1\nDF 0\nFL 1 2\n"),
            "d:3:4: error: DF value: must be in [2, 100000], got 0");
  EXPECT_EQ(FrequencyError("NDF 1\nIFREQ 1\nDF 2\nFL 2 1\n"),
            "d:4:6: error: FL value 2: must be greater than the previous value 2, got 1");
  EXPECT_EQ(FrequencyError("NDF 1\nIFREQ 1\nDF 2\nFL 0 1\n"),
            "d:4:4: error: FL value 1: must be > 0, got 0");
  EXPECT_EQ(FrequencyError("NDF 1\nIFREQ 3\nDF 2\nFL 1 2\n"),
            "d:2:7: error: IFREQ value: must be one of {1, 2}, got 3");
}

TEST(DeckFrequencyCardsTest, FreqErrors) {
  EXPECT_EQ(FrequencyError("FREQ 0 10 5\n"), "d:1:6: error: FREQ value 1: f_low must be > 0, got 0");
  EXPECT_EQ(FrequencyError("FREQ 10 5 5\n"),
            "d:1:9: error: FREQ value 2: f_high must be greater than f_low 10, got 5");
  EXPECT_EQ(FrequencyError("FREQ 1 10 2.5\n"),
            "d:1:11: error: FREQ value 3: number of points: expected an integer, got '2.5'");
  EXPECT_EQ(FrequencyError("FREQ 1 10 0\n"),
            "d:1:11: error: FREQ value 3: number of points must be in [2, 100000], got 0");
  EXPECT_EQ(FrequencyError("FREQ 1 10 5 8 20 5\n"),
            "d:1:13: error: FREQ value 4: f_low must not be below the previous range's f_high "
            "10, got 8");
  EXPECT_EQ(FrequencyError("FREQ 1 10\n"), "d:1:1: error: FREQ: expected at least 3 values, got 2");
}

TEST(DeckFrequencyCardsTest, FrequencyLimitsAreLocatedErrors) {
  // FREQ 0.1 1e308 50 reached the solver as f = inf Hz (robustness #23).
  EXPECT_EQ(FrequencyError("FREQ 0.1 1e308 50\n"),
            "d:1:10: error: FREQ value 2: magnitude above the limit of 1e+100 for any deck "
            "value, got 1e+308");
  EXPECT_EQ(FrequencyError("FREQ 1e-320 1 5\n"),
            "d:1:6: error: FREQ value 1: magnitude below the limit of 1e-100 for a deck value "
            "other than 0, got 1e-320");
  EXPECT_EQ(FrequencyError("FREQ 0.1 2e6 50\n"),
            "d:1:10: error: FREQ value 2: f_high must be at most 1000000 Hz (the limit), got "
            "2000000");
  EXPECT_EQ(FrequencyError("NDF 1\nIFREQ 1\nDF 2\nFL 1 2e6\n"),
            "d:4:6: error: FL value 2: must be at most 1000000 Hz (the limit), got 2000000");
  EXPECT_EQ(Frequencies("FREQ 1e5 1e6 2\n"), (std::vector<double>{1e5, 1e6}));
}

TEST(DeckFrequencyCardsTest, TotalPointsLimitIsCheckedBeforeThePointsAreMade) {
  // 100000 points in [1, 10], then one more in [10, 20] (10 is shared): 100001 points.
  EXPECT_EQ(FrequencyError("FREQ 1 10 100000 10 20 2\n"),
            "d:1:24: error: FREQ value 6: the frequency ranges up to this one have 100001 "
            "points, more than the limit of 100000 for all ranges together");
  EXPECT_EQ(FrequencyError("NDF 2\nIFREQ 1\nDF 100000 3\nFL 1 2 3\n"),
            "d:3:11: error: DF value 2: the frequency ranges up to this one have 100002 points, "
            "more than the limit of 100000 for all ranges together");
  // Ranges apart (not shared) count every point: 99998 + 2 = 100000 is the limit itself.
  EXPECT_EQ(Frequencies("FREQ 1 10 99998 11 20 2\n").size(), 100000u);
}

TEST(DeckFrequencyCardsTest, ProgramLimitOnNdf) {
  // Default 7 (FULL, FLEX); LATERAL's Table 6-3 allows 10.
  EXPECT_EQ(FrequencyError("NDF 8\nIFREQ 1\nDF 2 2 2 2 2 2 2 2\nFL 1 2 3 4 5 6 7 8 9\n"),
            "d:1:5: error: NDF value: must be in [1, 7], got 8");
  Schema ten;
  AddFrequencyCards(&ten, 10);
  const std::string deck10 =
      "NDF 10\nIFREQ 1\nDF 2 2 2 2 2 2 2 2 2 2\nFL 1 2 3 4 5 6 7 8 9 10 11\n";
  const std::vector<double> f = ReadFrequencies(ten.Validate(ParseDeck(deck10, "d")));
  ASSERT_EQ(f.size(), 11u);
  EXPECT_EQ(f.front(), 1.0);
  EXPECT_EQ(f.back(), 11.0);
  EXPECT_EQ(ten.Find("DF")->max_count, 10);
  EXPECT_EQ(ten.Find("DF")->fixed_format, "10I4");
  EXPECT_EQ(ten.Find("FL")->max_count, 11);
  EXPECT_EQ(FrequencySchema().Find("DF")->fixed_format, "7I4");
  EXPECT_EQ(ErrorOf([&] { ten.Validate(ParseDeck("NDF 11\n", "d")); }),
            "d:1:5: error: NDF value: must be in [1, 10], got 11");
  Schema none;
  EXPECT_THROW(AddFrequencyCards(&none, 0), std::invalid_argument);
}

TEST(DeckFrequencyCardsTest, IfreqMeaningIsQuotable) {
  const std::string meaning = kIfreqMeaning;
  EXPECT_NE(meaning.find("IFREQ = 1"), std::string::npos);
  EXPECT_NE(meaning.find("linearly"), std::string::npos);
  EXPECT_NE(meaning.find("logarithmically"), std::string::npos);
}

}  // namespace
}  // namespace railfreq::deck
