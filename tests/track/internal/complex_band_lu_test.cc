#include "track/internal/complex_band_lu.h"

#include <cmath>
#include <complex>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "support/compare_matrices.h"

namespace railfreq::track::internal {
namespace {

using Complex = std::complex<double>;
using testing::CompareMatrices;
using testing::MatrixCompareType;

double Uniform() { return std::rand() / static_cast<double>(RAND_MAX) - 0.5; }

/// A random complex band matrix (kl, ku) with a zero diagonal in places, so that the LU
/// has to pivot; returned dense and loaded into lu.
Eigen::MatrixXcd RandomBand(int n, int kl, int ku, ComplexBandLu* lu) {
  std::srand(7);
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(n, n);
  lu->SetZero();
  for (int j = 0; j < n; ++j) {
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i) {
      const Complex v = (i == j && j % 3 == 0) ? Complex(0.0, 0.0) : Complex(Uniform(), Uniform());
      a(i, j) = v;
      lu->data()[lu->Slot(i, j)] = v;
    }
  }
  return a;
}

TEST(ComplexBandLuTest, SolvesLikeDenseLuWithPivoting) {
  const int n = 40, kl = 3, ku = 2;
  ComplexBandLu lu(n, kl, ku);
  const Eigen::MatrixXcd a = RandomBand(n, kl, ku, &lu);
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(n, 3);
  ASSERT_EQ(lu.Factorize(), 0);
  Eigen::MatrixXcd x = b;
  lu.Solve(x.data(), 3);
  const Eigen::MatrixXcd expected = a.fullPivLu().solve(b);
  // Two LUs of a well-conditioned random matrix: round-off (seen ~1e-15).
  EXPECT_TRUE(CompareMatrices(x, expected, 1e-12 * expected.cwiseAbs().maxCoeff(),
                              MatrixCompareType::kAbsolute));
  EXPECT_LT((a * x - b).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(lu.DiagonalRatio(), 0.0);
  EXPECT_LE(lu.DiagonalRatio(), 1.0);
}

TEST(ComplexBandLuTest, SingularMatrixIsReported) {
  const int n = 5;
  ComplexBandLu lu(n, 1, 1);
  lu.SetZero();
  for (int i = 0; i < n; ++i) lu.data()[lu.Slot(i, i)] = 1.0;
  lu.data()[lu.Slot(2, 2)] = 0.0;   // a zero row and column: exactly singular
  EXPECT_EQ(lu.Factorize(), 3);     // LAPACK's info: U(2, 2) = 0 (1-based 3)
  EXPECT_EQ(lu.DiagonalRatio(), 0.0);
}

TEST(ComplexBandLuTest, NonFiniteEntryGivesNanRatio) {
  ComplexBandLu lu(4, 1, 1);
  lu.SetZero();
  for (int i = 0; i < 4; ++i) lu.data()[lu.Slot(i, i)] = 2.0;
  lu.data()[lu.Slot(1, 0)] = Complex(std::numeric_limits<double>::infinity(), 0.0);
  lu.Factorize();
  EXPECT_FALSE(lu.DiagonalRatio() >= 1e-12);   // NaN (or 0): never an accepted estimate
}

TEST(ComplexBandLuTest, StorageIsLapacksBandLayout) {
  EXPECT_EQ(ComplexBandLu::StorageBytes(1000, 4, 4), 1000u * (16u * 13u + 4u));
  EXPECT_THROW(ComplexBandLu(0, 1, 1), std::invalid_argument);
  EXPECT_THROW(ComplexBandLu(3, 3, 0), std::invalid_argument);
}

}  // namespace
}  // namespace railfreq::track::internal
