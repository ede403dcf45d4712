#include "railfreq/contact/equivalent_conicity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace railfreq::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// |Δr| at a turning point below which it counts as zero (Δr tables are given to 1e-6 m).
constexpr double kZeroDeltaR = 1e-12;  // m
/// Round-off allowance at the ends of the Δr table, m.
constexpr double kEdgeTol = 1e-12;
/// At an amplitude of the table's half-range the only admissible lower turning point is
/// the table's start; the turning point the energy balance S(y1 + 2ŷ) = S(y1) asks for may
/// lie at most this far beyond the table's end (|S(y2) − S(y1)| ≤ kEdgeShift·|Δr(y2) − Δr(y1)|)
/// to count as the table's end, m: 1 nm, a thousandth of the 1 µm to which Δr tables give
/// y, so tan γe changes by less than 1e-6 relative. Beyond it: kOutOfRange (no value).
constexpr double kEdgeShift = 1e-9;

/// 4-point Gauss–Legendre nodes and weights on [−1, 1].
constexpr std::array<double, 4> kGaussX{-0.8611363115940526, -0.3399810435848563,
                                        0.3399810435848563, 0.8611363115940526};
constexpr std::array<double, 4> kGaussW{0.3478548451374538, 0.6521451548625461,
                                        0.6521451548625461, 0.3478548451374538};

void CheckAmplitudes(const std::vector<double>& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] > 0.0) || !std::isfinite(a[i])) {
      throw std::invalid_argument(fmt::format(
          "equivalent conicity: amplitude {} must be positive and finite, got {} m", i, a[i]));
    }
  }
}

ConicityPoint Kinematic(const DeltaRFunction& dr, double amp, double y_eq, bool has_eq,
                        const KinematicConicityOptions& o) {
  ConicityPoint p;
  p.amplitude_m = amp;
  if (!has_eq) {
    p.status = ConicityStatus::kNoEquilibrium;
    return p;
  }
  const double w = 2.0 * amp;
  double lo = std::max(y_eq - w, dr.y_min());
  double hi = std::min(y_eq, dr.y_max() - w);
  // An amplitude equal to the table's half-range (ŷ = 7.1 mm on ±7.1 mm) may miss it by
  // round-off: accept a shortfall of kEdgeTol.
  if (lo > hi + kEdgeTol) {
    p.status = ConicityStatus::kOutOfRange;
    return p;
  }
  hi = std::max(hi, lo);
  auto upper = [&](double y1) { return std::min(y1 + w, dr.y_max()); };
  auto f = [&](double y1) { return dr.Integral(y1, upper(y1)); };
  double f_lo = f(lo), f_hi = f(hi);
  const bool at_edge = hi - lo <= kEdgeTol;
  if (at_edge) {
    // The only admissible y1 is at the table's edge (ŷ = its half-range): the root must lie
    // there up to round-off (kEdgeShift), else the oscillation needs Δr beyond the table.
    lo = hi = 0.5 * (lo + hi);
    const double f_edge = f(lo);
    const double df_dy1 = std::abs(dr.Value(upper(lo)) - dr.Value(lo));
    if (!(std::abs(f_edge) <= kEdgeShift * df_dy1)) {
      p.status = ConicityStatus::kOutOfRange;
      return p;
    }
  } else if (f_lo > 0.0 || f_hi < 0.0) {
    p.status = ConicityStatus::kOutOfRange;
    return p;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if (fm == 0.0) {
      lo = hi = mid;
      break;
    }
    (fm < 0.0 ? lo : hi) = mid;
  }
  const double y1 = 0.5 * (lo + hi);
  const double y2 = upper(y1);
  p.y_lower_m = y1;
  p.y_upper_m = y2;
  if (std::abs(dr.Value(y1)) <= kZeroDeltaR || std::abs(dr.Value(y2)) <= kZeroDeltaR) {
    p.status = ConicityStatus::kInfiniteWavelength;
    p.tan_gamma_e = 0.0;
    return p;
  }
  // C = (S(y1) + S(y2))/2; C − S(y) from the nearer turning point. At the table's edge the
  // residual S2 − S1 may be up to kEdgeShift·|Δr2 − Δr1| rather than round-off: there each
  // half is measured from its own turning point (C = S1 below the middle, S2 above), which
  // keeps C − S > 0 next to both turning points.
  const double half_residual = at_edge ? 0.0 : 0.5 * dr.Integral(y1, y2);  // (S2 − S1)/2 ≈ 0
  auto D = [&](double y, bool near_lower) {
    return near_lower ? -dr.Integral(y1, y) + half_residual
                      : dr.Integral(y, y2) - half_residual;
  };
  const int n = o.quadrature_panels;
  const double h = kPi / n;
  double integral = 0.0;  // ∫_0^π ŷ sin θ / √(C − S) dθ
  for (int k = 0; k < n; ++k) {
    const double mid = (k + 0.5) * h;
    for (int g = 0; g < 4; ++g) {
      const double theta = mid + 0.5 * h * kGaussX[g];
      const double y = y1 + amp * (1.0 - std::cos(theta));
      const double d = D(std::clamp(y, y1, y2), theta < 0.5 * kPi);
      if (!(d > 0.0)) {
        // The wheelset cannot pass this point (Δr not monotone): no oscillation of this
        // amplitude about y_eq, and no value (not tan γe = 0: the wavelength is not infinite).
        p.status = ConicityStatus::kNoOscillation;
        return p;
      }
      integral += 0.5 * h * kGaussW[g] * amp * std::sin(theta) / std::sqrt(d);
    }
  }
  p.status = ConicityStatus::kOk;
  p.wavelength_m = 2.0 * std::sqrt(o.e0_m * o.r0_m) * integral;
  p.tan_gamma_e = o.e0_m * o.r0_m * std::pow(2.0 * kPi / p.wavelength_m, 2);
  return p;
}

}  // namespace

bool KinematicConicityOptions::IsValid(std::string* why) const {
  auto fail = [&](std::string m) {
    if (why) *why = std::move(m);
    return false;
  };
  if (!(e0_m > 0.0) || !std::isfinite(e0_m)) {
    return fail(fmt::format("e0 must be positive, got {} m", e0_m));
  }
  if (!(r0_m > 0.0) || !std::isfinite(r0_m)) {
    return fail(fmt::format("r0 must be positive, got {} m", r0_m));
  }
  if (quadrature_panels < 16 || quadrature_panels > 10000000) {
    return fail(fmt::format("quadrature panels must be in [16, 1e7], got {}", quadrature_panels));
  }
  return true;
}

const char* ToString(ConicityStatus status) {
  switch (status) {
    case ConicityStatus::kOk:
      return "ok";
    case ConicityStatus::kInfiniteWavelength:
      return "infinite_wavelength";
    case ConicityStatus::kOutOfRange:
      return "out_of_range";
    case ConicityStatus::kNoEquilibrium:
      return "no_equilibrium";
    case ConicityStatus::kNoOscillation:
      return "no_oscillation";
  }
  return "?";
}

std::vector<ConicityPoint> KinematicEquivalentConicity(const DeltaRFunction& delta_r,
                                                       const std::vector<double>& amplitudes_m,
                                                       const KinematicConicityOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("equivalent conicity: " + why);
  CheckAmplitudes(amplitudes_m);
  double y_eq = 0.0;
  const bool has_eq = delta_r.Equilibrium(&y_eq);
  std::vector<ConicityPoint> out;
  out.reserve(amplitudes_m.size());
  for (double a : amplitudes_m) out.push_back(Kinematic(delta_r, a, y_eq, has_eq, options));
  return out;
}

std::vector<ConicityPoint> RegressionEquivalentConicity(const DeltaRFunction& delta_r,
                                                        const std::vector<double>& amplitudes_m) {
  CheckAmplitudes(amplitudes_m);
  std::vector<ConicityPoint> out;
  for (double a : amplitudes_m) {
    ConicityPoint p;
    p.amplitude_m = a;
    p.y_lower_m = -a;
    p.y_upper_m = a;
    if (-a < delta_r.y_min() - kEdgeTol || a > delta_r.y_max() + kEdgeTol) {
      p.status = ConicityStatus::kOutOfRange;
    } else {
      // ȳ = 0 on the symmetric interval: slope = ∫ y Δr dy / ∫ y² dy, ∫ y² = 2a³/3.
      const double lo = std::max(-a, delta_r.y_min()), hi = std::min(a, delta_r.y_max());
      const double slope = delta_r.FirstMoment(lo, hi) / (2.0 * a * a * a / 3.0);
      p.tan_gamma_e = 0.5 * slope;
      p.status = ConicityStatus::kOk;
    }
    out.push_back(p);
  }
  return out;
}

std::vector<double> AmplitudeGrid(double first_m, double step_m, double last_m) {
  if (!(first_m > 0.0) || !(step_m > 0.0) || !(last_m >= first_m) || !std::isfinite(last_m) ||
      !std::isfinite(step_m)) {
    throw std::invalid_argument(fmt::format(
        "amplitude grid: need 0 < first ≤ last and step > 0, got {} : {} : {} m", first_m,
        step_m, last_m));
  }
  const double n = std::floor((last_m - first_m) / step_m + 1e-9);
  if (n > 100000) throw std::invalid_argument("amplitude grid: more than 100000 amplitudes");
  std::vector<double> a;
  for (int i = 0; i <= static_cast<int>(n); ++i) a.push_back(first_m + i * step_m);
  return a;
}

}  // namespace railfreq::contact
