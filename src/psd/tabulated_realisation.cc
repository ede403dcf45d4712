#include "railfreq/psd/tabulated_realisation.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace railfreq::psd {

TabulatedRealisation::TabulatedRealisation(std::shared_ptr<const TrackRealisation> realisation, double s_min_m,
                                           double s_max_m, double step_m)
    : r_(std::move(realisation)), s0_(s_min_m), h_(step_m) {
  if (!r_) throw std::invalid_argument("TabulatedRealisation: no realisation");
  if (!(step_m > 0.0) || !(s_max_m > s_min_m) || !std::isfinite(s_min_m) || !std::isfinite(s_max_m)) {
    throw std::invalid_argument("TabulatedRealisation: need step > 0 and finite s_max > s_min");
  }
  const double points = (s_max_m - s_min_m) / step_m;
  if (!(points <= kMaxTabulatedPoints)) {
    throw std::invalid_argument(fmt::format(
        "tabulating the track realisation over {:.4g} m at {:.3g} m steps (lambda_min/40) needs "
        "{:.3g} points; the limit is {:.0e} (raise the minimum wavelength, lambda=, or shorten the run)",
        s_max_m - s_min_m, step_m, points, kMaxTabulatedPoints));
  }
  const size_t n = static_cast<size_t>(std::ceil((s_max_m - s_min_m) / h_)) + 2;
  f_.resize(n);
  d_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double s = s0_ + static_cast<double>(i) * h_;
    f_[i] = r_->Evaluate(s, 0);
    d_[i] = r_->Evaluate(s, 1);
  }
}

void TabulatedRealisation::Evaluate(double s, double* value, double* slope) const {
  const double x = (s - s0_) / h_;
  if (!(x >= 0.0) || x >= static_cast<double>(f_.size() - 1)) {
    *value = r_->Evaluate(s, 0);
    *slope = r_->Evaluate(s, 1);
    return;
  }
  const size_t i = static_cast<size_t>(x);
  const double t = x - static_cast<double>(i), t2 = t * t, t3 = t2 * t;
  // Hermite basis and its derivative (d/ds = d/dt / h).
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  *value = h00 * f_[i] + h10 * h_ * d_[i] + h01 * f_[i + 1] + h11 * h_ * d_[i + 1];
  const double g00 = (6 * t2 - 6 * t) / h_, g10 = 3 * t2 - 4 * t + 1, g01 = (6 * t - 6 * t2) / h_,
               g11 = 3 * t2 - 2 * t;
  *slope = g00 * f_[i] + g10 * d_[i] + g01 * f_[i + 1] + g11 * d_[i + 1];
}

}  // namespace railfreq::psd
