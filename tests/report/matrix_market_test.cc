// MatrixMarketText: read back by the test suite's own parser (support/matrix_market_parse.h),
// every double comes back bit for bit; zeros left out; bad input refused.
#include "railfreq/report/matrix_market.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/matrix_market_parse.h"

namespace railfreq::report {
namespace {

using testing::ParseMatrixMarket;

TEST(MatrixMarketTest, EveryDoubleComesBackExactly) {
  // Values whose shortest forms need 17 digits, extremes, a subnormal, and signed zeros.
  Eigen::MatrixXd m(3, 4);
  m << 1.0 / 3.0, -M_PI, 0.0, 1e308,                                       //
      std::numeric_limits<double>::denorm_min(), -0.0, 0.1 + 0.2, -2.5e-300,  //
      6.02214076e23, 0.0, -1.0, std::nextafter(1.0, 2.0);
  const std::string text = MatrixMarketText(m, {"first comment", "units: N/m"});
  const testing::ParsedMatrixMarket back = ParseMatrixMarket(text);
  ASSERT_EQ(back.matrix.rows(), 3);
  ASSERT_EQ(back.matrix.cols(), 4);
  EXPECT_EQ(back.entries, 9);   // 12 entries, 3 of them zero
  EXPECT_EQ(back.comments, (std::vector<std::string>{"first comment", "units: N/m"}));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      EXPECT_EQ(back.matrix(i, j), m(i, j)) << i << "," << j;   // bit-exact, not a tolerance
    }
  }
}

TEST(MatrixMarketTest, LayoutIsOneBasedColumnByColumn) {
  Eigen::MatrixXd m(2, 2);
  m << 0.0, 2.0, 3.0, 0.5;
  EXPECT_EQ(MatrixMarketText(m),
            "%%MatrixMarket matrix coordinate real general\n"
            "2 2 3\n"
            "2 1 3\n"
            "1 2 2\n"
            "2 2 0.5\n");
}

TEST(MatrixMarketTest, EmptyAndZeroMatricesHaveOnlyTheSizeLine) {
  EXPECT_EQ(MatrixMarketText(Eigen::MatrixXd(4, 0)),
            "%%MatrixMarket matrix coordinate real general\n4 0 0\n");
  const testing::ParsedMatrixMarket z = ParseMatrixMarket(MatrixMarketText(Eigen::MatrixXd::Zero(3, 2)));
  EXPECT_EQ(z.entries, 0);
  EXPECT_EQ(z.matrix, Eigen::MatrixXd::Zero(3, 2));
}

TEST(MatrixMarketTest, NonFiniteEntriesAndBrokenCommentsAreRefused) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Ones(2, 3);
  m(1, 2) = std::nan("");
  try {
    MatrixMarketText(m);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("entry (2, 3) is not finite"), std::string::npos) << e.what();
  }
  m(1, 2) = INFINITY;
  EXPECT_THROW(MatrixMarketText(m), std::invalid_argument);
  EXPECT_THROW(MatrixMarketText(Eigen::MatrixXd::Ones(1, 1), {"two\nlines"}), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::report
