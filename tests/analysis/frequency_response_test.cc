#include "railfreq/analysis/frequency_response.h"

#include <complex>

#include <gtest/gtest.h>

#include "support/compare_matrices.h"

namespace railfreq::analysis {
namespace {

using testing::CompareMatrices;
using testing::CompareRelative;
using testing::kRoundoffTol;
using testing::kTightTol;

linearize::LinearSystem Sdof(double m, double c, double k) {
  linearize::LinearSystem s;
  s.M = Eigen::MatrixXd::Constant(1, 1, m);
  s.C = Eigen::MatrixXd::Constant(1, 1, c);
  s.K = Eigen::MatrixXd::Constant(1, 1, k);
  s.Ku = Eigen::MatrixXd::Constant(1, 1, k);   // base excitation through spring and damper
  s.Cu = Eigen::MatrixXd::Constant(1, 1, c);
  s.input_x_m = {0.0};
  return s;
}

TEST(FrequencyResponseTest, BaseExcitedOscillatorMatchesClosedForm) {
  const double m = 2.0, k = 800.0, zeta = 0.07;
  const double c = 2 * zeta * std::sqrt(k * m);
  const linearize::LinearSystem s = Sdof(m, c, k);
  const std::vector<double> f{0.01, 1.0, std::sqrt(k / m) / (2 * M_PI), 7.5, 100.0};
  const auto r = SolveFrequencyResponse(s, f, [](double) { return Eigen::VectorXcd::Ones(1); });
  ASSERT_TRUE(r.ok()) << r.message;
  for (size_t i = 0; i < f.size(); ++i) {
    const double w = 2 * M_PI * f[i];
    const std::complex<double> num(k, w * c), den(k - w * w * m, w * c);
    EXPECT_TRUE(CompareRelative(std::abs(r.q(0, i)), std::abs(num / den), kTightTol));
  }
  // At resonance the transmissibility is sqrt(1 + 4ζ²)/(2ζ).
  EXPECT_TRUE(CompareRelative(std::abs(r.q(0, 2)), std::sqrt(1 + 4 * zeta * zeta) / (2 * zeta),
                              kTightTol));
  // ω → 0: unit transmissibility, |T| − 1 = O((f/fn)²).
  const double ratio = f[0] / f[2];
  EXPECT_NEAR(std::abs(r.q(0, 0)), 1.0, 2 * ratio * ratio);
}

TEST(FrequencyResponseTest, DenseAndSparseBackEndsAgree) {
  const int n = 30, m = 4;
  linearize::LinearSystem s;
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
  s.M = (a * a.transpose()) + n * Eigen::MatrixXd::Identity(n, n);
  // Sparse-ish tridiagonal stiffness and damping.
  s.K = Eigen::MatrixXd::Zero(n, n);
  s.C = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    s.K(i, i) = 2e4;
    s.C(i, i) = 30;
    if (i + 1 < n) s.K(i, i + 1) = s.K(i + 1, i) = -1e4, s.C(i, i + 1) = s.C(i + 1, i) = -10;
  }
  s.Ku = Eigen::MatrixXd::Random(n, m);
  s.Cu = Eigen::MatrixXd::Random(n, m);
  s.input_x_m = {3.0, 1.0, -1.0, -3.0};
  const std::vector<double> f{0.5, 1.0, 2.0, 5.0, 11.0};
  auto inputs = [&](double fr) { return TrackInputPhasors(s, fr, 20.0); };
  const auto dense = SolveFrequencyResponse(s, f, inputs, {SolverBackend::kDense});
  const auto sparse = SolveFrequencyResponse(s, f, inputs, {SolverBackend::kSparse});
  ASSERT_TRUE(dense.ok()) << dense.message;
  ASSERT_TRUE(sparse.ok()) << sparse.message;
  EXPECT_TRUE(CompareMatrices(dense.q.real(), sparse.q.real(), 1e-10));
  EXPECT_TRUE(CompareMatrices(dense.q.imag(), sparse.q.imag(), 1e-10));
}

TEST(FrequencyResponseTest, SeveralInputCasesShareOneFactorisationAndGiveTheSameNumbers) {
  linearize::LinearSystem s = Sdof(2.0, 3.0, 800.0);
  s.Ku = Eigen::MatrixXd::Constant(1, 2, 400.0);
  s.Cu = Eigen::MatrixXd::Constant(1, 2, 1.5);
  s.input_x_m = {1.0, -1.0};
  const std::vector<double> f{0.5, 3.0, 9.0};
  const InputAmplitudes a = [](double) { return Eigen::VectorXcd(Eigen::Vector2cd(1, 1)); };
  const InputAmplitudes b = [&](double fr) { return TrackInputPhasors(s, fr, 20.0); };
  for (auto backend : {SolverBackend::kDense, SolverBackend::kSparse}) {
    const auto both = SolveFrequencyResponses(s, f, {a, b}, {backend});
    ASSERT_EQ(both.size(), 2u);
    const auto ra = SolveFrequencyResponse(s, f, a, {backend});
    const auto rb = SolveFrequencyResponse(s, f, b, {backend});
    ASSERT_TRUE(both[0].ok() && both[1].ok() && ra.ok() && rb.ok());
    EXPECT_TRUE(CompareMatrices(both[0].q.real(), ra.q.real(), kRoundoffTol));
    EXPECT_TRUE(CompareMatrices(both[1].q.imag(), rb.q.imag(), kRoundoffTol));
    EXPECT_TRUE(CompareMatrices(both[1].u.real(), rb.u.real(), kRoundoffTol));
  }
  // A bad case fails all of them, with the reason.
  const InputAmplitudes bad = [](double) { return Eigen::VectorXcd::Ones(3); };
  const auto failed = SolveFrequencyResponses(s, f, {a, bad});
  EXPECT_EQ(failed[0].status, core::SolveStatus::kInvalidInput);
  EXPECT_EQ(failed[1].status, core::SolveStatus::kInvalidInput);
  EXPECT_NE(failed[0].message.find("size 3"), std::string::npos) << failed[0].message;
}

TEST(FrequencyResponseTest, SingularSystemIsReportedNotNaN) {
  // A free mass (no spring) at zero frequency: K − 0·M is singular.
  linearize::LinearSystem s = Sdof(1.0, 0.0, 0.0);
  for (auto backend : {SolverBackend::kDense, SolverBackend::kSparse}) {
    const auto r = SolveFrequencyResponse(s, {0.0}, [](double) { return Eigen::VectorXcd::Ones(1); },
                                          {backend});
    EXPECT_EQ(r.status, core::SolveStatus::kSingular);
    EXPECT_NE(r.message.find("singular"), std::string::npos) << r.message;
  }
}

TEST(FrequencyResponseTest, TrackPhasorsDelayTrailingWheels) {
  linearize::LinearSystem s = Sdof(1, 1, 1);
  s.Ku = Eigen::MatrixXd::Zero(1, 3);
  s.Cu = Eigen::MatrixXd::Zero(1, 3);
  s.input_x_m = {10.0, 7.5, -10.0};
  const double v = 25.0, f = 2.0;
  const Eigen::VectorXcd u = TrackInputPhasors(s, f, v);
  const double w = 2 * M_PI * f;
  EXPECT_NEAR(std::abs(u[0] - 1.0), 0.0, kRoundoffTol);
  EXPECT_NEAR(std::abs(u[1] - std::polar(1.0, -w * 2.5 / v)), 0.0, kRoundoffTol);
  EXPECT_NEAR(std::abs(u[2] - std::polar(1.0, -w * 20.0 / v)), 0.0, kRoundoffTol);
}

TEST(FrequencyResponseTest, RejectsWrongInputSize) {
  const linearize::LinearSystem s = Sdof(1, 1, 1);
  const auto r = SolveFrequencyResponse(s, {1.0}, [](double) { return Eigen::VectorXcd::Ones(2); });
  EXPECT_EQ(r.status, core::SolveStatus::kInvalidInput);
}

}  // namespace
}  // namespace railfreq::analysis

namespace railfreq::analysis {
namespace {

// max |a − b| / max |b| per column, the worst column.
double WorstColumnError(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  double worst = 0.0;
  for (Eigen::Index k = 0; k < b.cols(); ++k) {
    worst = std::max(worst, (a.col(k) - b.col(k)).cwiseAbs().maxCoeff() / b.col(k).cwiseAbs().maxCoeff());
  }
  return worst;
}

linearize::LinearSystem DenseSystem(int n, int inputs) {
  linearize::LinearSystem s;
  std::srand(7);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n), b = Eigen::MatrixXd::Random(n, n),
                        c = Eigen::MatrixXd::Random(n, n);
  s.M = a * a.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  s.K = 1e4 * (b * b.transpose() + n * Eigen::MatrixXd::Identity(n, n));
  s.C = 10.0 * (c * c.transpose());
  s.Ku = Eigen::MatrixXd::Random(n, inputs);
  s.Cu = Eigen::MatrixXd::Random(n, inputs);
  for (int j = 0; j < inputs; ++j) s.input_x_m.push_back(2.0 * j);
  return s;
}

TEST(FrequencyResponseSchurTest, DenseHundredDofSystemAgreesWithPerFrequencyLu) {
  const linearize::LinearSystem s = DenseSystem(100, 2);
  std::vector<double> f;
  for (int i = 0; i < 400; ++i) f.push_back(0.05 + 0.025 * i);   // through the resonances
  auto inputs = [&](double fr) { return TrackInputPhasors(s, fr, 25.0); };
  const auto schur = SolveFrequencyResponse(s, f, inputs, {SolverBackend::kSchur});
  const auto lu = SolveFrequencyResponse(s, f, inputs, {SolverBackend::kDense});
  ASSERT_TRUE(schur.ok() && lu.ok()) << schur.message << lu.message;
  EXPECT_LT(WorstColumnError(schur.q, lu.q), 1e-10);
  EXPECT_EQ(schur.lu_fallbacks, 0);   // the reduction serves every frequency here
  EXPECT_EQ(lu.lu_fallbacks, 0);
}

TEST(FrequencyResponseSchurTest, MasslessDofsAndSeveralCasesAgreeWithLu) {
  // Two masses joined through a series spring–damper node (massless, a first-order state),
  // the base input at mass 1; two input cases.
  linearize::LinearSystem s;
  s.M = Eigen::Vector3d(10.0, 5.0, 0.0).asDiagonal();
  s.K = Eigen::Matrix3d{{3e4, 0, -1e4}, {0, 1e4, 0}, {-1e4, 0, 1e4}};
  s.C = Eigen::Matrix3d{{20, -5, 0}, {-5, 5, 0}, {0, 0, 0}};
  s.C(1, 1) += 40.0;  // damper between node and mass 2
  s.C(2, 2) = 40.0;
  s.C(1, 2) = s.C(2, 1) = -40.0;
  s.Ku = Eigen::MatrixXd::Zero(3, 1);
  s.Ku(0, 0) = 2e4;
  s.Cu = Eigen::MatrixXd::Zero(3, 1);
  s.Cu(0, 0) = 15.0;
  s.input_x_m = {0.0};
  std::vector<double> f;
  for (int i = 1; i <= 300; ++i) f.push_back(0.03 * i);
  const std::vector<InputAmplitudes> cases = {[](double) { return Eigen::VectorXcd::Ones(1); },
                                              [](double fr) {
                                                return Eigen::VectorXcd::Constant(1, std::polar(2.0, fr));
                                              }};
  const auto schur = SolveFrequencyResponses(s, f, cases, {SolverBackend::kSchur});
  const auto lu = SolveFrequencyResponses(s, f, cases, {SolverBackend::kDense});
  for (int c = 0; c < 2; ++c) {
    ASSERT_TRUE(schur[c].ok() && lu[c].ok()) << schur[c].message << lu[c].message;
    EXPECT_LT(WorstColumnError(schur[c].q, lu[c].q), 1e-10) << c;
    EXPECT_EQ(schur[c].lu_fallbacks, 0);
  }
}

TEST(FrequencyResponseSchurTest, FallsBackToLuWhenTheReductionIsIllConditioned) {
  // A mass matrix with reciprocal condition ~1e-16 (below min_rcond): M11⁻¹ would carry no
  // digits, so every frequency is solved by LU, with LU's numbers.
  linearize::LinearSystem s = DenseSystem(6, 1);
  s.M = Eigen::MatrixXd::Identity(6, 6);
  s.M(5, 5) = 1e-16;
  s.M(4, 5) = s.M(5, 4) = 0.0;
  std::vector<double> f;
  for (int i = 1; i <= kSchurMinFrequencies; ++i) f.push_back(0.05 * i);
  auto inputs = [](double) { return Eigen::VectorXcd::Ones(1); };
  const auto schur = SolveFrequencyResponse(s, f, inputs, {SolverBackend::kSchur});
  const auto lu = SolveFrequencyResponse(s, f, inputs, {SolverBackend::kDense});
  ASSERT_TRUE(schur.ok() && lu.ok()) << schur.message << lu.message;
  EXPECT_EQ(schur.lu_fallbacks, kSchurMinFrequencies);
  // The same well-conditioned system by the reduction: no fallback.
  const linearize::LinearSystem good = DenseSystem(6, 1);
  EXPECT_EQ(SolveFrequencyResponse(good, f, inputs, {SolverBackend::kSchur}).lu_fallbacks, 0);
  // Too few frequencies to earn the reduction back: LU, counted.
  EXPECT_EQ(SolveFrequencyResponse(good, {1.0, 2.0}, inputs, {SolverBackend::kSchur}).lu_fallbacks, 2);
  EXPECT_EQ(WorstColumnError(schur.q, lu.q), 0.0);
  // A singular system is still reported by the LU path, not as NaN.
  linearize::LinearSystem free = DenseSystem(4, 1);
  free.K.setZero();
  free.C.setZero();
  const auto at_zero = SolveFrequencyResponse(free, {0.0}, inputs, {SolverBackend::kSchur});
  EXPECT_EQ(at_zero.status, core::SolveStatus::kSingular) << at_zero.message;
}

}  // namespace
}  // namespace railfreq::analysis
