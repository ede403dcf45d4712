#include "railfreq/psd/track_spectrum.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace railfreq::psd {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCm2ToM2 = 1e-4;

// --- FRA six classes (index 0 = class 1, worst) -------------------------------------------
// Av: track_psd.md (Hamid–Yang) = Alkan 2013 Table 2.2.1; Aa, Ωs: Alkan 2013 Table 2.2.1.
// All A in cm²·rad/m; Ωc = 0.8245 rad/m for every class.
constexpr std::array<double, 6> kFraAv = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};
constexpr std::array<double, 6> kFraAa = {3.3634, 1.2107, 0.4128, 0.3027, 0.0762, 0.0339};
constexpr std::array<double, 6> kFraOmegaS = {0.6046, 0.9308, 0.8520, 1.1312, 0.8209, 0.4380};
constexpr double kFraOmegaC = 0.8245;
constexpr double kFraK = 0.25;

// --- Fryba's FRA form (track_psd.md): cycles/m; A numerically in m (S in m²/(cycle/m)).
constexpr std::array<double, 6> kFrybaA = {15.53e-8, 8.85e-8, 4.92e-8,
                                           2.75e-8,  1.57e-8, 0.98e-8};
constexpr double kFrybaOmega1 = 23.3e-3;
constexpr double kFrybaOmega2 = 13.1e-2;
constexpr double kFrybaMinWavelengthM = 1.524;   // 5 ft
constexpr double kFrybaMaxWavelengthM = 304.8;   // 1000 ft

// --- ORE B176 / ERRI (track_psd.md), A in m·rad, Ω in rad/m.
constexpr double kErriOmegaC = 0.8246;
constexpr double kErriOmegaR = 0.0206;
constexpr double kErriOmegaS = 0.4380;
struct ErriLevel {
  double aa, av, ag;
};
constexpr ErriLevel kErriLow = {2.119e-7, 4.032e-7, 5.32e-8};
constexpr ErriLevel kErriHigh = {6.125e-7, 1.080e-6, 1.032e-7};

// --- SNCF (track_psd.md): S(n) = A/(1 + n/n0)³, A in m³.
constexpr double kSncfN0 = 0.0489;
constexpr double kSncfAGood = 0.509 * 308e-6;
constexpr double kSncfAPoor = 1.790 * 308e-6;

std::string Num(double v) { return fmt::format("{:g}", v); }

void CheckClass(int track_class, const char* what) {
  if (track_class < 1 || track_class > 6) {
    throw std::invalid_argument(fmt::format("{}: track class {} is not in 1..6", what,
                                            track_class));
  }
}

std::string UnitLabel(Irregularity c, SpatialUnit u) {
  const std::string q = c == Irregularity::kCrossLevel ? "rad²" : "m²";
  return q + (u == SpatialUnit::kPerRadPerMetre ? "/(rad/m)" : "/(cycle/m)");
}

std::string RailConvention(Irregularity c) {
  switch (c) {
    case Irregularity::kVertical: return "half-sum of the two rails (z_L + z_R)/2";
    case Irregularity::kAlignment: return "half-sum of the two rails (y_L + y_R)/2";
    case Irregularity::kCrossLevel: return "angle (z_L − z_R)/(2b), b = 0.75 m";
    case Irregularity::kGauge: return "gauge variation y_L − y_R";
  }
  return "";
}

// Hamid–Yang shape Ωc²/(Ω²(Ω²+Ωc²)) (1/(rad/m)²·… : multiply by A in m²·rad/m).
double HamidYangShape(double w, double wc) { return wc * wc / (w * w * (w * w + wc * wc)); }

}  // namespace

const char* ToString(Irregularity c) {
  switch (c) {
    case Irregularity::kVertical: return "vertical";
    case Irregularity::kAlignment: return "alignment";
    case Irregularity::kCrossLevel: return "cross-level";
    case Irregularity::kGauge: return "gauge";
  }
  return "?";
}

const char* UnitOf(Irregularity c) { return c == Irregularity::kCrossLevel ? "rad" : "m"; }

// --- TrackSpectrum -----------------------------------------------------------------------

TrackSpectrum::TrackSpectrum(Definition definition) : definition_(std::move(definition)) {
  if (!definition_.s_per_rad_per_m) {
    throw std::invalid_argument("TrackSpectrum: no density function");
  }
  if (!(definition_.min_wavelength_m >= 0.0) ||
      !(definition_.max_wavelength_m > definition_.min_wavelength_m)) {
    throw std::invalid_argument("TrackSpectrum: validity range needs 0 <= min < max wavelength");
  }
  std::sort(definition_.breakpoints_rad_per_m.begin(), definition_.breakpoints_rad_per_m.end());
}

double TrackSpectrum::PerRadPerMetre(double omega) const {
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw std::invalid_argument(
        fmt::format("TrackSpectrum: wavenumber {} rad/m must be > 0 and finite", omega));
  }
  const double lambda = kTwoPi / omega;
  if (limited_ && (lambda < limit_min_m_ || lambda > limit_max_m_)) return 0.0;
  if (definition_.zero_outside_validity &&
      (lambda < definition_.min_wavelength_m * (1 - 1e-14) ||
       lambda > definition_.max_wavelength_m * (1 + 1e-14))) {
    return 0.0;
  }
  return scale_ * definition_.s_per_rad_per_m(omega);
}

double TrackSpectrum::PerCyclePerMetre(double n) const {
  if (!(n > 0.0) || !std::isfinite(n)) {
    throw std::invalid_argument(
        fmt::format("TrackSpectrum: wavenumber {} cycle/m must be > 0 and finite", n));
  }
  return kTwoPi * PerRadPerMetre(kTwoPi * n);
}

double TrackSpectrum::Temporal(double frequency_hz, double speed_mps) const {
  if (!(speed_mps > 0.0) || !std::isfinite(speed_mps)) {
    throw std::invalid_argument(
        fmt::format("TrackSpectrum: speed {} m/s must be > 0 and finite", speed_mps));
  }
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz)) {
    throw std::invalid_argument(
        fmt::format("TrackSpectrum: frequency {} Hz must be > 0 and finite", frequency_hz));
  }
  return PerCyclePerMetre(frequency_hz / speed_mps) / speed_mps;
}

double TrackSpectrum::MeanSquare(double min_wavelength_m, double max_wavelength_m) const {
  if (!(min_wavelength_m > 0.0) || !(max_wavelength_m > min_wavelength_m) ||
      !std::isfinite(max_wavelength_m)) {
    throw std::invalid_argument(fmt::format(
        "TrackSpectrum::MeanSquare: needs 0 < min < max < inf wavelength, got {} .. {} m",
        min_wavelength_m, max_wavelength_m));
  }
  double lo_lambda = min_wavelength_m, hi_lambda = max_wavelength_m;
  if (limited_) {
    lo_lambda = std::max(lo_lambda, limit_min_m_);
    hi_lambda = std::min(hi_lambda, limit_max_m_);
  }
  if (definition_.zero_outside_validity) {
    lo_lambda = std::max(lo_lambda, definition_.min_wavelength_m);
    hi_lambda = std::min(hi_lambda, definition_.max_wavelength_m);
  }
  if (!(hi_lambda > lo_lambda)) return 0.0;
  const double w_lo = kTwoPi / hi_lambda, w_hi = kTwoPi / lo_lambda;
  std::vector<double> cuts = {w_lo};
  for (double b : definition_.breakpoints_rad_per_m) {
    if (b > w_lo && b < w_hi) cuts.push_back(b);
  }
  cuts.push_back(w_hi);
  // 8-point Gauss–Legendre nodes and weights on [-1, 1].
  static constexpr std::array<double, 4> kX = {0.1834346424956498, 0.5255324099163290,
                                               0.7966664774136267, 0.9602898564975363};
  static constexpr std::array<double, 4> kW = {0.3626837833783620, 0.3137066458778873,
                                               0.2223810344533745, 0.1012285362903763};
  const double panel = std::log(10.0) / 64.0;
  double sum = 0.0;
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double u0 = std::log(cuts[i]), u1 = std::log(cuts[i + 1]);
    const int panels = std::max(1, static_cast<int>(std::ceil((u1 - u0) / panel)));
    const double h = (u1 - u0) / panels;
    for (int p = 0; p < panels; ++p) {
      const double mid = u0 + (p + 0.5) * h, half = 0.5 * h;
      for (int k = 0; k < 4; ++k) {
        for (double sign : {-1.0, 1.0}) {
          const double w = std::exp(mid + sign * half * kX[k]);
          // Evaluate inside the segment without the inclusive-edge tests of PerRadPerMetre.
          sum += half * kW[k] * w * scale_ * definition_.s_per_rad_per_m(w);
        }
      }
    }
  }
  return sum;
}

std::string TrackSpectrum::description() const {
  std::string s = fmt::format("{}, {}: {}; one-sided, {}", definition_.name,
                              ToString(definition_.component), definition_.formula,
                              UnitLabel(definition_.component, definition_.native_unit));
  if (definition_.native_unit == SpatialUnit::kPerCyclePerMetre) {
    s += " (= 2π S(Ω))";
  }
  s += ", " + definition_.convention;
  if (definition_.min_wavelength_m > 0.0 || std::isfinite(definition_.max_wavelength_m)) {
    s += fmt::format("; valid for wavelengths {}–{} m", Num(definition_.min_wavelength_m),
                     Num(definition_.max_wavelength_m));
  }
  if (scale_ != 1.0) s += fmt::format("; scaled ×{}", Num(scale_));
  if (limited_) {
    s += fmt::format("; limited to wavelengths {}–{} m (0 outside)", Num(limit_min_m_),
                     Num(limit_max_m_));
  }
  return s;
}

std::string TrackSpectrum::unit() const { return UnitOf(definition_.component); }

TrackSpectrum TrackSpectrum::Scaled(double factor) const {
  if (!(factor >= 0.0) || !std::isfinite(factor)) {
    throw std::invalid_argument(
        fmt::format("TrackSpectrum::Scaled: factor {} must be >= 0 and finite", factor));
  }
  TrackSpectrum out = *this;
  out.scale_ *= factor;
  return out;
}

TrackSpectrum TrackSpectrum::Limited(double min_wavelength_m, double max_wavelength_m) const {
  if (!(min_wavelength_m >= 0.0) || !(max_wavelength_m > min_wavelength_m)) {
    throw std::invalid_argument(
        fmt::format("TrackSpectrum::Limited: needs 0 <= min < max wavelength, got {} .. {} m",
                    min_wavelength_m, max_wavelength_m));
  }
  TrackSpectrum out = *this;
  out.limit_min_m_ = limited_ ? std::max(limit_min_m_, min_wavelength_m) : min_wavelength_m;
  out.limit_max_m_ = limited_ ? std::min(limit_max_m_, max_wavelength_m) : max_wavelength_m;
  out.limited_ = true;
  out.definition_.breakpoints_rad_per_m.push_back(kTwoPi / out.limit_min_m_);
  if (std::isfinite(out.limit_max_m_)) {
    out.definition_.breakpoints_rad_per_m.push_back(kTwoPi / out.limit_max_m_);
  }
  return out;
}

// --- Forms ----------------------------------------------------------------------------------

// Rail convention of the FRA forms: neither track_psd.md nor Alkan 2013 says for the
// Hamid–Yang k-form. Taken as the half-sum, as Alkan 2013 (Marmara MSc thesis, the UM set) labels the same shape; this is
// also what makes the FRA cross-level form 4·k·Av… (4× the profile at short wavelengths)
// the full difference of two uncorrelated rails: S_(zL−zR) = 4 S_(zL+zR)/2.
TrackSpectrum FraHamidYang(int track_class, Irregularity c) {
  CheckClass(track_class, "FraHamidYang");
  if (c == Irregularity::kCrossLevel || c == Irregularity::kGauge) {
    throw std::invalid_argument(fmt::format(
        "FraHamidYang: no {} spectrum in the Hamid–Yang form (sources give vertical and "
        "alignment only); use the seed 003 set (FRA-SEED003) for cross-level and gauge",
        ToString(c)));
  }
  const bool vertical = c == Irregularity::kVertical;
  const double a_cm2 = (vertical ? kFraAv : kFraAa)[track_class - 1];
  const double a = a_cm2 * kCm2ToM2;
  TrackSpectrum::Definition d;
  d.component = c;
  d.name = fmt::format("FRA class {} (Hamid–Yang)", track_class);
  d.formula = fmt::format("S(Ω) = k {0} Ωc²/(Ω²(Ω²+Ωc²)), k = 0.25, {0} = {1} cm²·rad/m, "
                          "Ωc = 0.8245 rad/m",
                          vertical ? "Av" : "Aa", Num(a_cm2));
  d.native_unit = SpatialUnit::kPerRadPerMetre;
  d.convention = RailConvention(c) + " (the sources do not state it)";
  d.s_per_rad_per_m = [a](double w) { return kFraK * a * HamidYangShape(w, kFraOmegaC); };
  return TrackSpectrum(std::move(d));
}

// Alkan 2013 (Marmara MSc thesis) §2.2 (OCR text), re-derived:
//  * eqs. 2.2, 2.3 print the numerator "A·Ω²": the Ω² would cancel, leaving A/(Ω²+Ωc²), a
//    Lorentzian that is not the FRA form the table's Ωc belongs to. Read as A·Ωc² (the
//    Hamid–Yang shape of track_psd.md, OCR dropping the subscript c).
//  * eqs. 2.4 and 2.5 are printed identically, both with Av: kept as printed (no source here
//    gives Aa or another coefficient for the horizontal half-difference).
//  * no factor k = 0.25 is printed: kept, so these half-sums are 4× the Hamid–Yang k-form of
//    track_psd.md with the same Av, Aa (2× in rms).
//  * Table 2.2.1 gives A in cm²·rad/m, so Φ is in cm²/(rad/m): × 1e-4 for m².
//  * Half-differences are converted to this library's components: cross-level angle
//    (z_L − z_R)/(2b) = d/b (d the half-difference), S = Φd/b²; gauge y_L − y_R = 2d,
//    S = 4 Φd. b = 0.75 m is not in the seed (ERRI value, standard gauge).
TrackSpectrum FraSixClassSeed003(int track_class, Irregularity c) {
  CheckClass(track_class, "FraSixClassSeed003");
  const int i = track_class - 1;
  const double av = kFraAv[i] * kCm2ToM2, aa = kFraAa[i] * kCm2ToM2, ws = kFraOmegaS[i];
  TrackSpectrum::Definition d;
  d.component = c;
  d.name = fmt::format("FRA class {} (seed 003 Table 2.2.1, UM six-class set)", track_class);
  d.native_unit = SpatialUnit::kPerRadPerMetre;
  const double b2 = kHalfContactDistanceM * kHalfContactDistanceM;
  // Half-difference shape of eqs. 2.4/2.5: 4 Av Ωc²/((Ω²+Ωc²)(Ω²+Ωs²)).
  auto half_difference = [av, ws](double w) {
    const double wc2 = kFraOmegaC * kFraOmegaC;
    return 4.0 * av * wc2 / ((w * w + wc2) * (w * w + ws * ws));
  };
  switch (c) {
    case Irregularity::kVertical:
      d.formula = fmt::format("Φ(Ω) = Av Ωc²/(Ω²(Ω²+Ωc²)) (eq. 2.3 re-derived), Av = {} "
                              "cm²·rad/m, Ωc = 0.8245 rad/m",
                              Num(kFraAv[i]));
      d.convention = "half-sum of the two rails (z_L + z_R)/2";
      d.s_per_rad_per_m = [av](double w) { return av * HamidYangShape(w, kFraOmegaC); };
      break;
    case Irregularity::kAlignment:
      d.formula = fmt::format("Φ(Ω) = Aa Ωc²/(Ω²(Ω²+Ωc²)) (eq. 2.2 re-derived), Aa = {} "
                              "cm²·rad/m, Ωc = 0.8245 rad/m",
                              Num(kFraAa[i]));
      d.convention = "half-sum of the two rails (y_L + y_R)/2";
      d.s_per_rad_per_m = [aa](double w) { return aa * HamidYangShape(w, kFraOmegaC); };
      break;
    case Irregularity::kCrossLevel:
      d.formula = fmt::format("S(Ω) = Φd(Ω)/b², Φd = 4 Av Ωc²/((Ω²+Ωc²)(Ω²+Ωs²)) (eq. 2.5, "
                              "half-difference of vertical), Av = {} cm²·rad/m, Ωc = 0.8245, "
                              "Ωs = {} rad/m, b = 0.75 m",
                              Num(kFraAv[i]), Num(ws));
      d.convention = "angle (z_L − z_R)/(2b) = half-difference/b, b = 0.75 m";
      d.s_per_rad_per_m = [half_difference, b2](double w) { return half_difference(w) / b2; };
      break;
    case Irregularity::kGauge:
      d.formula = fmt::format("S(Ω) = 4 Φd(Ω), Φd = 4 Av Ωc²/((Ω²+Ωc²)(Ω²+Ωs²)) (eq. 2.4, "
                              "half-difference of horizontal, Av as printed), Av = {} "
                              "cm²·rad/m, Ωc = 0.8245, Ωs = {} rad/m",
                              Num(kFraAv[i]), Num(ws));
      d.convention = "gauge variation y_L − y_R = 2 × half-difference";
      d.s_per_rad_per_m = [half_difference](double w) { return 4.0 * half_difference(w); };
      break;
  }
  return TrackSpectrum(std::move(d));
}

// track_psd.md lists A "(m³)"; S(n) = A·[Ω2²(n²+Ω1²)/(n⁴(n²+Ω2²))] and the bracket is in
// m², so S in m²/(cycle/m) = m³ needs A in m: m³ is the unit of S. The values are used as
// printed. Alkan 2013 eq. 1.2 prints (φ²+φ1²) in the denominator too (it would cancel); it is
// (φ²+φ2²) as here. These A give S(n) 13–74× below the Hamid–Yang classes at n = 0.1
// cycle/m (not the same data; not resolved here).
TrackSpectrum FraFryba(int track_class) {
  CheckClass(track_class, "FraFryba");
  const double a = kFrybaA[track_class - 1];
  TrackSpectrum::Definition d;
  d.component = Irregularity::kVertical;
  d.name = fmt::format("FRA class {} (Fryba)", track_class);
  d.formula = fmt::format("S(n) = A Ω2²(n²+Ω1²)/(n⁴(n²+Ω2²)), A = {} m, Ω1 = 0.0233, "
                          "Ω2 = 0.131 cycle/m",
                          Num(a));
  d.native_unit = SpatialUnit::kPerCyclePerMetre;
  d.convention = "vertical profile (the source does not state the rail convention)";
  d.min_wavelength_m = kFrybaMinWavelengthM;
  d.max_wavelength_m = kFrybaMaxWavelengthM;
  d.s_per_rad_per_m = [a](double w) {
    const double n = w / kTwoPi, n2 = n * n;
    const double o1 = kFrybaOmega1 * kFrybaOmega1, o2 = kFrybaOmega2 * kFrybaOmega2;
    return a * o2 * (n2 + o1) / (n2 * n2 * (n2 + o2)) / kTwoPi;
  };
  return TrackSpectrum(std::move(d));
}

TrackSpectrum Erri(bool high, Irregularity c) {
  const ErriLevel& lv = high ? kErriHigh : kErriLow;
  TrackSpectrum::Definition d;
  d.component = c;
  d.name = high ? "ERRI high disturbance" : "ERRI low disturbance";
  d.native_unit = SpatialUnit::kPerRadPerMetre;
  // Sc·b² → Sv as Ω → ∞ (half-difference = half-sum for uncorrelated rails): vertical and
  // alignment are half-sums, cross-level the angle (z_L − z_R)/(2b). The gauge quantity is
  // not defined in track_psd.md; read as the gauge variation y_L − y_R.
  d.convention = RailConvention(c);
  if (c == Irregularity::kGauge) d.convention += " (as usually read; the source does not say)";
  const double wc2 = kErriOmegaC * kErriOmegaC, wr2 = kErriOmegaR * kErriOmegaR,
               ws2 = kErriOmegaS * kErriOmegaS;
  auto base = [wc2, wr2](double w) { return wc2 / ((w * w + wr2) * (w * w + wc2)); };
  auto diff = [wc2, wr2, ws2](double w) {
    const double w2 = w * w;
    return wc2 * w2 / ((w2 + wr2) * (w2 + wc2) * (w2 + ws2));
  };
  const std::string consts = "Ωc = 0.8246, Ωr = 0.0206 rad/m";
  switch (c) {
    case Irregularity::kVertical: {
      const double a = lv.av;
      d.formula = fmt::format("S(Ω) = Av Ωc²/((Ω²+Ωr²)(Ω²+Ωc²)), Av = {} m·rad, {}", Num(a),
                              consts);
      d.s_per_rad_per_m = [a, base](double w) { return a * base(w); };
      break;
    }
    case Irregularity::kAlignment: {
      const double a = lv.aa;
      d.formula = fmt::format("S(Ω) = Aa Ωc²/((Ω²+Ωr²)(Ω²+Ωc²)), Aa = {} m·rad, {}", Num(a),
                              consts);
      d.s_per_rad_per_m = [a, base](double w) { return a * base(w); };
      break;
    }
    case Irregularity::kCrossLevel: {
      const double a = lv.av / (kHalfContactDistanceM * kHalfContactDistanceM);
      d.formula = fmt::format(
          "S(Ω) = (Av/b²) Ωc²Ω²/((Ω²+Ωr²)(Ω²+Ωc²)(Ω²+Ωs²)), Av = {} m·rad, b = 0.75 m, {}, "
          "Ωs = 0.438 rad/m",
          Num(lv.av), consts);
      d.s_per_rad_per_m = [a, diff](double w) { return a * diff(w); };
      break;
    }
    case Irregularity::kGauge: {
      const double a = lv.ag;
      d.formula = fmt::format(
          "S(Ω) = Ag Ωc²Ω²/((Ω²+Ωr²)(Ω²+Ωc²)(Ω²+Ωs²)), Ag = {} m·rad, {}, Ωs = 0.438 rad/m",
          Num(a), consts);
      d.s_per_rad_per_m = [a, diff](double w) { return a * diff(w); };
      break;
    }
  }
  return TrackSpectrum(std::move(d));
}

TrackSpectrum Sncf(bool poor, Irregularity c) {
  if (c != Irregularity::kVertical) {
    throw std::invalid_argument(
        fmt::format("Sncf: no {} spectrum (the SNCF form is given for vertical only)",
                    ToString(c)));
  }
  const double a = poor ? kSncfAPoor : kSncfAGood;
  TrackSpectrum::Definition d;
  d.component = c;
  d.name = poor ? "SNCF poor track" : "SNCF good track";
  d.formula = fmt::format("S(n) = A/(1 + n/n0)³, A = {}×308e-6 m³, n0 = 0.0489 cycle/m",
                          poor ? "1.790" : "0.509");
  d.native_unit = SpatialUnit::kPerCyclePerMetre;
  d.convention = "vertical profile (the source does not state the rail convention)";
  d.s_per_rad_per_m = [a](double w) {
    const double x = 1.0 + w / kTwoPi / kSncfN0;
    return a / (x * x * x) / kTwoPi;
  };
  return TrackSpectrum(std::move(d));
}

TrackSpectrum PowerLaw(double c, double n_exponent, Irregularity comp, SpatialUnit unit) {
  if (!(c >= 0.0) || !std::isfinite(c) || !std::isfinite(n_exponent)) {
    throw std::invalid_argument(fmt::format(
        "PowerLaw: C = {} must be >= 0 and finite, n = {} finite", c, n_exponent));
  }
  const bool per_cycle = unit == SpatialUnit::kPerCyclePerMetre;
  TrackSpectrum::Definition d;
  d.component = comp;
  d.name = "TRKVPSD power law";
  d.formula = fmt::format("{} = C·λⁿ, C = {} {}·m^(1−n){}, n = {}, λ in m",
                          per_cycle ? "S(n)" : "S(Ω)", Num(c),
                          comp == Irregularity::kCrossLevel ? "rad²" : "m²",
                          per_cycle ? "" : "/rad", Num(n_exponent));
  d.native_unit = unit;
  d.convention = RailConvention(comp);
  d.s_per_rad_per_m = [c, n_exponent, per_cycle](double w) {
    const double s = c * std::pow(kTwoPi / w, n_exponent);
    return per_cycle ? s / kTwoPi : s;
  };
  return TrackSpectrum(std::move(d));
}

TrackSpectrum Tabulated(std::vector<double> x, std::vector<double> s, SpatialUnit unit,
                        Irregularity c, std::string name) {
  if (x.size() != s.size()) {
    throw std::invalid_argument(fmt::format("Tabulated '{}': {} abscissae but {} values", name,
                                            x.size(), s.size()));
  }
  if (x.size() < 2) {
    throw std::invalid_argument(
        fmt::format("Tabulated '{}': needs at least 2 points, got {}", name, x.size()));
  }
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0) || !std::isfinite(x[i])) {
      throw std::invalid_argument(fmt::format(
          "Tabulated '{}': point {}: wavenumber {} must be > 0 and finite", name, i + 1, x[i]));
    }
    if (i > 0 && !(x[i] > x[i - 1])) {
      throw std::invalid_argument(fmt::format(
          "Tabulated '{}': point {}: wavenumber {} is not greater than the previous {}", name,
          i + 1, x[i], x[i - 1]));
    }
    if (!(s[i] > 0.0) || !std::isfinite(s[i])) {
      throw std::invalid_argument(fmt::format(
          "Tabulated '{}': point {}: PSD {} must be > 0 and finite (log-log interpolation)",
          name, i + 1, s[i]));
    }
  }
  const bool per_cycle = unit == SpatialUnit::kPerCyclePerMetre;
  std::vector<double> ln_w(x.size()), ln_s(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double w = per_cycle ? kTwoPi * x[i] : x[i];
    ln_w[i] = std::log(w);
    ln_s[i] = std::log(per_cycle ? s[i] / kTwoPi : s[i]);
  }
  TrackSpectrum::Definition d;
  d.component = c;
  d.name = name;
  d.formula = fmt::format("tabulated {} at {} points, {} = {}…{} {}, log-log interpolation, "
                          "0 outside",
                          per_cycle ? "S(n)" : "S(Ω)", x.size(), per_cycle ? "n" : "Ω",
                          Num(x.front()), Num(x.back()), per_cycle ? "cycle/m" : "rad/m");
  d.native_unit = unit;
  d.convention = RailConvention(c);
  const double w_min = std::exp(ln_w.front()), w_max = std::exp(ln_w.back());
  d.min_wavelength_m = kTwoPi / w_max;
  d.max_wavelength_m = kTwoPi / w_min;
  d.zero_outside_validity = true;
  for (double lw : ln_w) d.breakpoints_rad_per_m.push_back(std::exp(lw));
  d.s_per_rad_per_m = [ln_w, ln_s](double w) {
    const double u = std::log(w);
    if (u <= ln_w.front()) return std::exp(ln_s.front());
    if (u >= ln_w.back()) return std::exp(ln_s.back());
    const size_t j = std::upper_bound(ln_w.begin(), ln_w.end(), u) - ln_w.begin();
    const double t = (u - ln_w[j - 1]) / (ln_w[j] - ln_w[j - 1]);
    return std::exp(ln_s[j - 1] + t * (ln_s[j] - ln_s[j - 1]));
  };
  return TrackSpectrum(std::move(d));
}

TrackSpectrum ReadTabulated(const std::filesystem::path& file, Irregularity c) {
  const std::string name = file.string();
  auto error = [&name](int line, const std::string& message) {
    return std::runtime_error(line > 0 ? fmt::format("{}:{}: error: {}", name, line, message)
                                       : fmt::format("{}: error: {}", name, message));
  };
  std::ifstream in(file);
  if (!in) throw error(0, "cannot open the track PSD table");
  std::vector<double> x, s;
  std::vector<int> lines;
  bool have_header = false;
  SpatialUnit unit = SpatialUnit::kPerCyclePerMetre;
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const size_t hash = raw.find('#');
    if (hash != std::string::npos) raw.erase(hash);
    std::replace(raw.begin(), raw.end(), ',', ' ');
    std::replace(raw.begin(), raw.end(), '\t', ' ');
    std::replace(raw.begin(), raw.end(), '\r', ' ');
    std::istringstream fields(raw);
    std::vector<std::string> tok;
    for (std::string t; fields >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    if (!have_header) {
      if (tok.size() == 2 && tok[0] == "n_cycles_per_m" && tok[1] == "s_per_cycle_per_m") {
        unit = SpatialUnit::kPerCyclePerMetre;
      } else if (tok.size() == 2 && tok[0] == "omega_rad_per_m" && tok[1] == "s_per_rad_per_m") {
        unit = SpatialUnit::kPerRadPerMetre;
      } else {
        throw error(line_no, "expected the header 'n_cycles_per_m s_per_cycle_per_m' or "
                             "'omega_rad_per_m s_per_rad_per_m', got '" + tok[0] +
                                 (tok.size() > 1 ? " " + tok[1] : std::string()) + "...'");
      }
      have_header = true;
      continue;
    }
    if (tok.size() != 2) {
      throw error(line_no, fmt::format("expected two numbers, got {} fields", tok.size()));
    }
    double v[2];
    for (int k = 0; k < 2; ++k) {
      size_t used = 0;
      try {
        v[k] = std::stod(tok[k], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tok[k].size()) {
        throw error(line_no, fmt::format("'{}' is not a number", tok[k]));
      }
    }
    if (!x.empty() && !(v[0] > x.back())) {
      throw error(line_no, fmt::format("wavenumber {} is not greater than the previous {}",
                                       tok[0], Num(x.back())));
    }
    if (!(v[0] > 0.0) || !std::isfinite(v[0])) {
      throw error(line_no, fmt::format("wavenumber {} must be > 0", tok[0]));
    }
    if (!(v[1] > 0.0) || !std::isfinite(v[1])) {
      throw error(line_no, fmt::format("PSD {} must be > 0 (log-log interpolation)", tok[1]));
    }
    x.push_back(v[0]);
    s.push_back(v[1]);
    lines.push_back(line_no);
  }
  if (!have_header) throw error(0, "no header line (the file is empty)");
  if (x.size() < 2) {
    throw error(line_no, fmt::format("needs at least 2 points, got {}", x.size()));
  }
  return Tabulated(std::move(x), std::move(s), unit, c, "table " + name);
}

}  // namespace railfreq::psd
