#include "railfreq/contact/fastsim.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <fmt/format.h>

namespace railfreq::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

void RequireFinite(double v, const char* field) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("Fastsim: {} must be finite, got {}", field, v));
  }
}

void RequirePositive(double v, const char* field) {
  if (!(v > 0.0)) {
    throw std::invalid_argument(fmt::format("Fastsim: {} must be > 0, got {}", field, v));
  }
}

void RequireNonNegative(double v, const char* field) {
  if (!(v >= 0.0)) {
    throw std::invalid_argument(fmt::format("Fastsim: {} must be ≥ 0, got {}", field, v));
  }
}

void RequireGrid(int n, const char* field) {
  if (n < 1 || n > kFastsimMaxGrid) {
    throw std::invalid_argument(
        fmt::format("Fastsim: {} must be in 1 … {}, got {}", field, kFastsimMaxGrid, n));
  }
}

void Validate(const FastsimInput& in) {
  RequireFinite(in.a_m, "a_m");
  RequireFinite(in.b_m, "b_m");
  RequireFinite(in.normal_force_n, "normal_force_n");
  RequireFinite(in.friction_coefficient, "friction_coefficient");
  RequireFinite(in.shear_modulus_pa, "shear_modulus_pa");
  RequireFinite(in.poisson_ratio, "poisson_ratio");
  RequireFinite(in.xi, "xi");
  RequireFinite(in.eta, "eta");
  RequireFinite(in.phi_per_m, "phi_per_m");
  RequirePositive(in.a_m, "a_m");
  RequirePositive(in.b_m, "b_m");
  RequireNonNegative(in.normal_force_n, "normal_force_n");
  RequireNonNegative(in.friction_coefficient, "friction_coefficient");
  RequirePositive(in.shear_modulus_pa, "shear_modulus_pa");
  if (!(in.poisson_ratio >= 0.0 && in.poisson_ratio <= 0.5)) {
    throw std::invalid_argument(fmt::format(
        "Fastsim: poisson_ratio must be in Kalker's [0, 0.5], got {}", in.poisson_ratio));
  }
  RequireGrid(in.nx, "nx");
  RequireGrid(in.ny, "ny");
  const double a_over_b = in.a_m / in.b_m;
  if (!(std::isfinite(a_over_b) && a_over_b > 0.0)) {
    throw std::invalid_argument(fmt::format("Fastsim: a_m/b_m must be finite and > 0, got {}/{}",
                                            in.a_m, in.b_m));
  }
}

/// Sum over the grid of (1 − x²/a² − y²/b²) ΔA at the element midpoints, m².
double PressureShapeSum(const FastsimInput& in) {
  const double dy = 2.0 * in.b_m / in.ny;
  double sum = 0.0;
  for (int j = 0; j < in.ny; ++j) {
    const double t = -1.0 + (j + 0.5) * (2.0 / in.ny);  // y_j / b
    const double c = std::max(0.0, 1.0 - t * t);
    const double half = in.a_m * std::sqrt(c);           // a(y_j)
    const double dx = 2.0 * half / in.nx;
    for (int k = 0; k < in.nx; ++k) {
      const double s = 1.0 - (k + 0.5) * (2.0 / in.nx);  // x_k / a(y_j)
      sum += c * (1.0 - s * s) * dx * dy;
    }
  }
  return sum;
}

/// Forward mode: a value and its derivatives with respect to the six FastsimVariable inputs.
/// Its value is computed by the same operations as with double, so the forces do not depend
/// on whether the Jacobian is requested. (Measured at 20 × 20 against hand-written dual
/// numbers: with double[6] derivatives 5.4 times slower at -O2 and 1.06 at -O3, with an
/// Eigen::Array<double, 6, 1> 1.4 and 1.1 times slower.)
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, kNumFastsimVariables, 1>>;

/// |(x, y)| by std::hypot; for Dual the derivative (x dx + y dy)/|(x, y)|, 0 at the origin,
/// where it is not used (the projection needs |p| > bound ≥ 0).
double Norm(double x, double y) { return std::hypot(x, y); }
Dual Norm(const Dual& x, const Dual& y) {
  const double r = std::hypot(x.value(), y.value());
  if (!(r > 0.0)) return Dual(r, Dual::DerType::Zero());
  return Dual(r, (x.value() / r) * x.derivatives() + (y.value() / r) * y.derivatives());
}

double Value(double x) { return x; }
double Value(const Dual& x) { return x.value(); }

/// Creepages divided by the scale `scale` (so that the marched tractions cannot overflow),
/// and the traction bound factor μ p_s / scale. The forces are homogeneous of degree 0 in S
/// (tractions and bound both scale with 1/S), so S carries no derivative.
template <typename T>
struct ScaledProblem {
  T xi, eta, phi;  ///< ξ/S, η/S, φ/S (1/m)
  T inv_l1, inv_l2, inv_l3;
  T bound;         ///< μ p_s / S, Pa
  double scale;    ///< S
};

template <typename T>
struct Sums {
  T fx = 0.0, fy = 0.0, mz = 0.0;
  double adhesion_area = 0.0, area = 0.0;
};

/// One strip at y = y_j (t = y_j/b), marched from the leading edge; adds to `sums`.
template <typename T>
void MarchStrip(const FastsimInput& in, const ScaledProblem<T>& sp, const T& a_m,
                const T& b_m, double t, const T& dy, Sums<T>* sums) {
  const T y = t * b_m;
  const double c = std::max(0.0, 1.0 - t * t);
  const T half = a_m * std::sqrt(c);
  const T dx = 2.0 * half / in.nx;
  const T da = dx * dy;
  // Rigid-slip gradient dp/dx in adhesion: (ξ/L1 − φ y/L3, η/L2 + φ x/L3).
  const T gx = sp.xi * sp.inv_l1 - sp.phi * y * sp.inv_l3;
  const T gy = sp.eta * sp.inv_l2;
  T px = 0.0, py = 0.0, x_prev = half;
  for (int k = 0; k < in.nx; ++k) {
    const double s = 1.0 - (k + 0.5) * (2.0 / in.nx);
    const T x = s * half;
    const T step = x_prev - x;
    const T x_mid = 0.5 * (x_prev + x);
    px -= step * gx;
    py -= step * (gy + sp.phi * x_mid * sp.inv_l3);
    const T g = sp.bound * c * (1.0 - s * s);
    const T norm = Norm(px, py);
    if (Value(norm) > Value(g)) {
      const T ratio = g / norm;
      px *= ratio;
      py *= ratio;
    } else {
      sums->adhesion_area += Value(da);
    }
    sums->fx += px * da;
    sums->fy += py * da;
    sums->mz += (x * py - y * px) * da;
    sums->area += Value(da);
    x_prev = x;
  }
}

/// Kalker's coefficient C (value `c`, ∂C/∂(a/b) `dc`) as a function of the inputs a, b.
template <typename T>
T CoefficientOf(double c, double dc, double a, double b);
template <>
double CoefficientOf<double>(double c, double, double, double) { return c; }
template <>
Dual CoefficientOf<Dual>(double c, double dc, double a, double b) {
  Dual r(c, Dual::DerType::Zero());
  r.derivatives()[kFastsimA] = dc / b;            // ∂(a/b)/∂a = 1/b
  r.derivatives()[kFastsimB] = -dc * a / (b * b);  // ∂(a/b)/∂b = −a/b²
  return r;
}

/// The inputs ξ, η, φ, N, a, b as T: constants for double, seeded variables for Dual.
template <typename T>
T Input(double value, FastsimVariable) { return value; }
template <>
Dual Input<Dual>(double value, FastsimVariable v) {
  return Dual(value, kNumFastsimVariables, v);  // derivative 1 in column v
}

/// L1, L2, L3 (m/Pa; header) from C_ij(a/b) with ∂C_ij/∂(a/b) `dc`.
template <typename T>
void Flexibilities(const FastsimInput& in, const KalkerCoefficients& c,
                   const KalkerCoefficients& dc, T* l1, T* l2, T* l3) {
  using std::sqrt;
  const double g = in.shear_modulus_pa;
  const T a = Input<T>(in.a_m, kFastsimA), b = Input<T>(in.b_m, kFastsimB);
  const T c11 = CoefficientOf<T>(c.c11, dc.c11, in.a_m, in.b_m);
  const T c22 = CoefficientOf<T>(c.c22, dc.c22, in.a_m, in.b_m);
  const T c23 = CoefficientOf<T>(c.c23, dc.c23, in.a_m, in.b_m);
  *l1 = 8.0 * a / (3.0 * g * c11);
  *l2 = 8.0 * a / (3.0 * g * c22);
  *l3 = kPi * a * sqrt(a / b) / (4.0 * g * c23);
}

/// The creep forces and moment (fx, fy, mz); sets r's flexibilities and adhesion fraction.
/// `scale` > 0 (see ScaledProblem); `shape_sum` is PressureShapeSum(in).
template <typename T>
void Solve(const FastsimInput& in, const KalkerCoefficients& dc, double scale,
           double shape_sum, FastsimResult* r, T* fx, T* fy, T* mz) {
  const T a = Input<T>(in.a_m, kFastsimA), b = Input<T>(in.b_m, kFastsimB);
  T l1, l2, l3;
  Flexibilities(in, r->coefficients, dc, &l1, &l2, &l3);
  r->l1_m_per_pa = Value(l1);
  r->l2_m_per_pa = Value(l2);
  r->l3_m_per_pa = Value(l3);

  ScaledProblem<T> sp;
  sp.scale = scale;
  sp.xi = Input<T>(in.xi, kFastsimXi) / scale;
  sp.eta = Input<T>(in.eta, kFastsimEta) / scale;
  sp.phi = Input<T>(in.phi_per_m, kFastsimPhi) / scale;
  sp.inv_l1 = 1.0 / l1;
  sp.inv_l2 = 1.0 / l2;
  sp.inv_l3 = 1.0 / l3;
  // The shape sum is a b times a constant of the grid: ∂/∂a = sum/a, ∂/∂b = sum/b.
  T sum = shape_sum;
  if constexpr (std::is_same_v<T, Dual>) {
    sum.derivatives()[kFastsimA] = shape_sum / in.a_m;
    sum.derivatives()[kFastsimB] = shape_sum / in.b_m;
  }
  const T p_s = Input<T>(in.normal_force_n, kFastsimNormal) / sum;
  sp.bound = in.friction_coefficient * p_s / scale;

  Sums<T> sums;
  const T dy = 2.0 * b / in.ny;
  for (int j = 0; j < in.ny; ++j) {
    MarchStrip(in, sp, a, b, -1.0 + (j + 0.5) * (2.0 / in.ny), dy, &sums);
  }
  *fx = sums.fx * scale;
  *fy = sums.fy * scale;
  *mz = sums.mz * scale;
  r->adhesion_fraction = sums.area > 0.0 ? sums.adhesion_area / sums.area : 1.0;
}

}  // namespace

FastsimResult Fastsim(const FastsimInput& in) { return Fastsim(in, nullptr); }

FastsimResult Fastsim(const FastsimInput& in, FastsimJacobian* jacobian) {
  Validate(in);
  FastsimResult r;
  const double a = in.a_m, b = in.b_m;
  KalkerCoefficients dc;
  r.coefficients = KalkerLinearCoefficients(a / b, in.poisson_ratio, &dc);
  if (jacobian != nullptr) *jacobian = FastsimJacobian{};

  const double scale =
      std::max({std::abs(in.xi), std::abs(in.eta), std::abs(in.phi_per_m) * std::max(a, b)});
  if (!std::isfinite(scale)) {
    throw std::invalid_argument(
        fmt::format("Fastsim: phi_per_m × max(a_m, b_m) overflows ({} × {})", in.phi_per_m,
                    std::max(a, b)));
  }
  if (jacobian == nullptr) {
    if (scale == 0.0) {  // no creepage: no traction, full adhesion
      Flexibilities(in, r.coefficients, dc, &r.l1_m_per_pa, &r.l2_m_per_pa, &r.l3_m_per_pa);
      return r;
    }
    Solve<double>(in, dc, scale, PressureShapeSum(in), &r, &r.fx_n, &r.fy_n, &r.mz_nm);
  } else {
    // At zero creepage every element is in adhesion (p = 0 ≤ bound): F = 0, adhesion
    // fraction 1, and the creepage columns are the linear ones (zero if μN = 0).
    Dual f[3];
    Solve<Dual>(in, dc, scale == 0.0 ? 1.0 : scale, PressureShapeSum(in), &r, &f[0], &f[1],
                &f[2]);
    r.fx_n = f[0].value();
    r.fy_n = f[1].value();
    r.mz_nm = f[2].value();
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < kNumFastsimVariables; ++k) jacobian->d[i][k] = f[i].derivatives()[k];
    }
    if (scale == 0.0) {
      r.adhesion_fraction = 1.0;
      if (!(in.friction_coefficient * in.normal_force_n > 0.0)) *jacobian = FastsimJacobian{};
    }
  }
  if (!(std::isfinite(r.fx_n) && std::isfinite(r.fy_n) && std::isfinite(r.mz_nm))) {
    throw std::invalid_argument(
        "Fastsim: inputs outside the representable range (a non-finite force resulted)");
  }
  return r;
}

}  // namespace railfreq::contact
