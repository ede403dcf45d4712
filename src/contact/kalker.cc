#include "railfreq/contact/kalker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace railfreq::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Kalker 1990, table E.3 (source and cross-check: see kalker.h). Each row:
// g, C11, C22, C23, C33, each at ν = 0, 0.25, 0.5.
const std::array<KalkerTableRow, 10> kAOverBAtMostOne{{
    {0.1, {2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {0.334, 0.473, 0.731}, {6.42, 8.28, 11.7}},
    {0.2, {2.59, 3.37, 4.81}, {2.59, 2.63, 2.66}, {0.483, 0.603, 0.809}, {3.46, 4.27, 5.66}},
    {0.3, {2.68, 3.44, 4.8}, {2.68, 2.75, 2.81}, {0.607, 0.715, 0.889}, {2.49, 2.96, 3.72}},
    {0.4, {2.78, 3.53, 4.82}, {2.78, 2.88, 2.98}, {0.72, 0.823, 0.977}, {2.02, 2.32, 2.77}},
    {0.5, {2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {0.827, 0.929, 1.07}, {1.74, 1.93, 2.22}},
    {0.6, {2.98, 3.72, 4.91}, {2.98, 3.14, 3.31}, {0.93, 1.03, 1.18}, {1.56, 1.68, 1.86}},
    {0.7, {3.09, 3.81, 4.97}, {3.09, 3.28, 3.48}, {1.03, 1.14, 1.29}, {1.43, 1.5, 1.6}},
    {0.8, {3.19, 3.91, 5.05}, {3.19, 3.41, 3.65}, {1.13, 1.25, 1.4}, {1.34, 1.37, 1.42}},
    {0.9, {3.29, 4.01, 5.12}, {3.29, 3.54, 3.82}, {1.23, 1.36, 1.51}, {1.27, 1.27, 1.27}},
    {1.0, {3.4, 4.12, 5.2}, {3.4, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}},
}};

const std::array<KalkerTableRow, 10> kBOverAAtMostOne{{
    {0.1, {10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}, {0.795, 0.526, 0.228}},
    {0.2, {6.96, 7.78, 8.82}, {6.96, 8.14, 9.79}, {5.72, 6.63, 7.89}, {0.828, 0.601, 0.341}},
    {0.3, {5.57, 6.34, 7.34}, {5.57, 6.4, 7.51}, {3.79, 4.32, 5.01}, {0.868, 0.674, 0.446}},
    {0.4, {4.84, 5.57, 6.57}, {4.84, 5.48, 6.31}, {2.88, 3.24, 3.7}, {0.912, 0.747, 0.549}},
    {0.5, {4.37, 5.1, 6.11}, {4.37, 4.9, 5.56}, {2.35, 2.62, 2.96}, {0.958, 0.819, 0.65}},
    {0.6, {4.06, 4.78, 5.8}, {4.06, 4.5, 5.04}, {2.01, 2.23, 2.5}, {1.01, 0.892, 0.751}},
    {0.7, {3.82, 4.54, 5.58}, {3.82, 4.21, 4.67}, {1.76, 1.95, 2.18}, {1.05, 0.965, 0.852}},
    {0.8, {3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}, {1.1, 1.04, 0.954}},
    {0.9, {3.51, 4.22, 5.3}, {3.51, 3.81, 4.16}, {1.44, 1.59, 1.77}, {1.16, 1.11, 1.06}},
    {1.0, {3.4, 4.12, 5.2}, {3.4, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}},
}};

void CheckArguments(double a_over_b, double nu) {
  if (!(a_over_b > 0.0) || !std::isfinite(a_over_b)) {
    throw std::invalid_argument(
        fmt::format("Kalker: a/b must be positive and finite, got {}", a_over_b));
  }
  if (!(nu >= 0.0 && nu <= 0.5)) {
    throw std::invalid_argument(fmt::format(
        "Kalker: Poisson ratio must be in the tabulated range [0, 0.5], got {}", nu));
  }
}

// 1/C quadratic through the three ν nodes, limited to the bracketing nodes' range.
double InterpolatePoisson(const std::array<double, 3>& c, double nu) {
  for (int i = 0; i < 3; ++i) {
    if (nu == kKalkerPoissonNodes[i]) return c[i];
  }
  const double l0 = 8.0 * (nu - 0.25) * (nu - 0.5);
  const double l1 = -16.0 * nu * (nu - 0.5);
  const double l2 = 8.0 * nu * (nu - 0.25);
  const double value = 1.0 / (l0 / c[0] + l1 / c[1] + l2 / c[2]);
  const double left = nu < 0.25 ? c[0] : c[1];
  const double right = nu < 0.25 ? c[1] : c[2];
  return std::clamp(value, std::min(left, right), std::max(left, right));
}

struct AtNu {
  double c11, c22, c23, c33;
};

AtNu RowAtPoisson(const KalkerTableRow& row, double nu) {
  return {InterpolatePoisson(row.c11, nu), InterpolatePoisson(row.c22, nu),
          InterpolatePoisson(row.c23, nu), InterpolatePoisson(row.c33, nu)};
}

}  // namespace

const std::array<KalkerTableRow, 10>& KalkerTableAOverBAtMostOne() { return kAOverBAtMostOne; }
const std::array<KalkerTableRow, 10>& KalkerTableBOverAAtMostOne() { return kBOverAAtMostOne; }

KalkerCoefficients KalkerLinearCoefficients(double a_over_b, double poisson_ratio) {
  return KalkerLinearCoefficients(a_over_b, poisson_ratio, nullptr);
}

KalkerCoefficients KalkerLinearCoefficients(double a_over_b, double poisson_ratio,
                                            KalkerCoefficients* d_da_over_b) {
  CheckArguments(a_over_b, poisson_ratio);
  const std::array<KalkerTableRow, 10>& table =
      a_over_b <= 1.0 ? kAOverBAtMostOne : kBOverAAtMostOne;
  double g = a_over_b <= 1.0 ? a_over_b : 1.0 / a_over_b;
  // Snap to a node within round-off (1/(1/0.3) need not be 0.3), so nodes are exact.
  const double tenths = 10.0 * g;
  const int nearest = static_cast<int>(std::lround(tenths));
  if (nearest >= 1 && nearest <= 10 && std::abs(tenths - nearest) <= 1e-12) {
    g = table[nearest - 1].g;
  }
  KalkerCoefficients out;
  if (g < table.front().g) {
    g = table.front().g;
    out.clamped = true;
  }
  // Row `lower` holds g = (lower + 1)/10; g ≥ 0.1 here.
  int lower = std::clamp(static_cast<int>(std::floor(10.0 * g + 1e-12)) - 1, 0, 9);
  if (lower < 9 && g < table[lower].g) --lower;  // floor rounding just above a node
  lower = std::max(lower, 0);
  if (d_da_over_b != nullptr) {
    // Slope in g of the interval the value is computed on ([0.9, 1] at g = 1), times dg/d(a/b).
    const int i0 = std::min(lower, 8);
    const AtNu s0 = RowAtPoisson(table[i0], poisson_ratio);
    const AtNu s1 = RowAtPoisson(table[i0 + 1], poisson_ratio);
    const double dg = out.clamped ? 0.0 : a_over_b <= 1.0 ? 1.0 : -g * g;
    const double k = dg / (table[i0 + 1].g - table[i0].g);
    *d_da_over_b = KalkerCoefficients{};
    d_da_over_b->c11 = (s1.c11 - s0.c11) * k;
    d_da_over_b->c22 = (s1.c22 - s0.c22) * k;
    d_da_over_b->c23 = (s1.c23 - s0.c23) * k;
    d_da_over_b->c33 = (s1.c33 - s0.c33) * k;
    d_da_over_b->clamped = out.clamped;
  }
  if (lower == 9) {
    const AtNu v = RowAtPoisson(table[9], poisson_ratio);
    out.c11 = v.c11;
    out.c22 = v.c22;
    out.c23 = v.c23;
    out.c33 = v.c33;
    return out;
  }
  const KalkerTableRow& r0 = table[lower];
  const KalkerTableRow& r1 = table[lower + 1];
  const double w = (g - r0.g) / (r1.g - r0.g);
  const AtNu v0 = RowAtPoisson(r0, poisson_ratio);
  const AtNu v1 = RowAtPoisson(r1, poisson_ratio);
  auto lerp = [w](double x0, double x1) { return w == 0.0 ? x0 : (1.0 - w) * x0 + w * x1; };
  out.c11 = lerp(v0.c11, v1.c11);
  out.c22 = lerp(v0.c22, v1.c22);
  out.c23 = lerp(v0.c23, v1.c23);
  out.c33 = lerp(v0.c33, v1.c33);
  return out;
}

KalkerCoefficients KalkerSlenderAsymptotes(double a_over_b, double poisson_ratio) {
  CheckArguments(a_over_b, poisson_ratio);
  const double nu = poisson_ratio;
  KalkerCoefficients out;
  out.c33 = std::numeric_limits<double>::quiet_NaN();
  if (a_over_b <= 1.0) {
    const double g = a_over_b;
    out.c11 = kPi * kPi / (4.0 * (1.0 - nu));
    out.c22 = kPi * kPi / 4.0;
    out.c23 = kPi * std::sqrt(g) / (3.0 * (1.0 - nu)) * (1.0 + nu * (std::log(16.0 / g) - 5.0));
  } else {
    const double g = 1.0 / a_over_b;
    const double lambda = std::log(16.0 / (g * g));
    const double c = 3.0 - std::log(4.0);
    const double d = (1.0 - nu) * lambda + 2.0 * nu;
    out.c11 = 2.0 * kPi / ((lambda - 2.0 * nu) * g) * (1.0 + c / (lambda - 2.0 * nu));
    out.c22 = 2.0 * kPi / (g * d) * (1.0 + (1.0 - nu) * c / d);
    out.c23 = 2.0 * kPi / (3.0 * std::pow(g, 1.5) * ((1.0 - nu) * lambda - 2.0 + 4.0 * nu));
  }
  return out;
}

}  // namespace railfreq::contact
