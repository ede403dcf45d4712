#pragma once
/// LU factorisation with partial pivoting, P A = L U, of a complex n × n band matrix with kl
/// sub- and ku super-diagonals, by LAPACK zgbtrf / zgbtrs (reference LAPACK, a dependency
/// of SuiteSparse). Storage is LAPACK's band layout: A(i, j) at row kl + ku + i − j of
/// column j of a (2 kl + ku + 1) × n column-major array (the first kl rows hold the fill of
/// the pivoting), 16 (2 kl + ku + 1) + 4 bytes per row of A. Work O(n kl (kl + ku)) per
/// factorisation, O(n (2 kl + ku)) per right-hand side.
#include <complex>
#include <cstddef>
#include <vector>

namespace railfreq::track::internal {

class ComplexBandLu {
 public:
  using Complex = std::complex<double>;

  /// @param n ≥ 1, kl, ku ≥ 0. @throws std::invalid_argument otherwise.
  ComplexBandLu(int n, int kl, int ku);

  /// Bytes of the band storage and pivots (what one factorisation holds).
  static std::size_t StorageBytes(int n, int kl, int ku);

  /// A = 0 (the whole band, fill rows included): start of an assembly.
  void SetZero();
  /// Position in data() of A(i, j), |i − j| inside the band (not checked).
  std::size_t Slot(int i, int j) const {
    return static_cast<std::size_t>(j) * ldab_ + (kl_ + ku_ + i - j);
  }
  Complex* data() { return ab_.data(); }

  /// Factorises the assembled A in place. Returns LAPACK's info: 0 success, k > 0 when
  /// U(k−1, k−1) is exactly zero (A singular).
  int Factorize();
  /// min_i |U_ii| / max_i |U_ii| of the factorisation (0 for a singular one; NaN if A held
  /// a non-finite entry): the same estimate as UMFPACK's RCOND.
  double DiagonalRatio() const;
  /// Solves A X = B in place for the n × num_rhs column-major B (after Factorize() == 0).
  void Solve(Complex* b, int num_rhs) const;

  int rows() const { return n_; }

 private:
  int n_, kl_, ku_, ldab_;
  std::vector<Complex> ab_;
  std::vector<int> pivots_;
};

}  // namespace railfreq::track::internal
