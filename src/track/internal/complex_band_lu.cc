#include "track/internal/complex_band_lu.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

// LAPACK (Fortran interface, 32-bit integers; the trailing argument is the hidden length of
// the character argument).
extern "C" {
void zgbtrf_(const int* m, const int* n, const int* kl, const int* ku, std::complex<double>* ab,
             const int* ldab, int* ipiv, int* info);
void zgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs,
             const std::complex<double>* ab, const int* ldab, const int* ipiv,
             std::complex<double>* b, const int* ldb, int* info, std::size_t trans_length);
}

namespace railfreq::track::internal {

ComplexBandLu::ComplexBandLu(int n, int kl, int ku)
    : n_(n), kl_(kl), ku_(ku), ldab_(2 * kl + ku + 1) {
  if (n < 1 || kl < 0 || ku < 0 || kl >= n || ku >= n) {
    throw std::invalid_argument(
        fmt::format("ComplexBandLu: n = {}, kl = {}, ku = {} (need n ≥ 1, 0 ≤ kl, ku < n)", n,
                    kl, ku));
  }
  ab_.resize(static_cast<std::size_t>(ldab_) * n);
  pivots_.resize(n);
}

std::size_t ComplexBandLu::StorageBytes(int n, int kl, int ku) {
  return static_cast<std::size_t>(n) *
         (sizeof(Complex) * static_cast<std::size_t>(2 * kl + ku + 1) + sizeof(int));
}

void ComplexBandLu::SetZero() { std::fill(ab_.begin(), ab_.end(), Complex(0.0, 0.0)); }

int ComplexBandLu::Factorize() {
  int info = 0;
  zgbtrf_(&n_, &n_, &kl_, &ku_, ab_.data(), &ldab_, pivots_.data(), &info);
  return info;
}

double ComplexBandLu::DiagonalRatio() const {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (int j = 0; j < n_; ++j) {
    const double u = std::abs(ab_[Slot(j, j)]);
    if (!std::isfinite(u)) return std::numeric_limits<double>::quiet_NaN();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  return hi > 0.0 ? lo / hi : 0.0;
}

void ComplexBandLu::Solve(Complex* b, int num_rhs) const {
  if (num_rhs <= 0) return;
  int info = 0;
  const char trans = 'N';
  zgbtrs_(&trans, &n_, &kl_, &ku_, &num_rhs, ab_.data(), &ldab_, pivots_.data(), b, &n_, &info,
          1);
  if (info != 0) {
    throw std::logic_error(fmt::format("ComplexBandLu::Solve: zgbtrs info = {}", info));
  }
}

}  // namespace railfreq::track::internal
