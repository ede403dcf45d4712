#include "railfreq/track/discrete_rail_model.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <umfpack.h>


namespace railfreq::track {

namespace {

using Complex = std::complex<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

/// Upper bound on the number of elements (a guard against absurd options).
constexpr double kMaxElements = 2e6;

bool Finite(double x) { return std::isfinite(x); }

/// Two positions closer than this (m) are the same node.
double NodeTolerance(double track_length_m) { return 1e-9 * std::max(1.0, track_length_m); }

/// Euler–Bernoulli element stiffness / EI: (1/h³)[12 6h −12 6h; 6h 4h² −6h 2h²; …],
/// DOFs (w1, θ1, w2, θ2).
Eigen::Matrix4d BendingStiffness(double h) {
  Eigen::Matrix4d k;
  k << 12, 6 * h, -12, 6 * h,
       6 * h, 4 * h * h, -6 * h, 2 * h * h,
       -12, -6 * h, 12, -6 * h,
       6 * h, 2 * h * h, -6 * h, 4 * h * h;
  return k / (h * h * h);
}

/// ∫ Nᵀ N dx of the Hermite cubics: (h/420)[156 22h 54 −13h; …]. Times m: consistent
/// mass; times s or c: the consistent Winkler foundation stiffness or damping.
Eigen::Matrix4d ShapeProduct(double h) {
  Eigen::Matrix4d n;
  n << 156, 22 * h, 54, -13 * h,
       22 * h, 4 * h * h, 13 * h, -3 * h * h,
       54, 13 * h, 156, -22 * h,
       -13 * h, -3 * h * h, -22 * h, 4 * h * h;
  return n * (h / 420.0);
}

void AddElement(const Eigen::Matrix4d& a, int first_dof, Triplets* t) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (a(i, j) != 0.0) t->emplace_back(first_dof + i, first_dof + j, a(i, j));
    }
  }
}

/// Spring (or dashpot) of coefficient k between DOFs a and b.
void AddLink(int a, int b, double k, Triplets* t) {
  if (k == 0.0) return;
  t->emplace_back(a, a, k);
  t->emplace_back(b, b, k);
  t->emplace_back(a, b, -k);
  t->emplace_back(b, a, -k);
}

struct SymbolicDeleter {
  void operator()(void* p) const { umfpack_zl_free_symbolic(&p); }
};
struct NumericDeleter {
  void operator()(void* p) const { umfpack_zl_free_numeric(&p); }
};

}  // namespace

bool DiscreteRailOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why) *why = message;
    return false;
  };
  if (!(rail.bending_stiffness_n_m2 > 0.0 && Finite(rail.bending_stiffness_n_m2))) {
    return fail("rail bending stiffness EI must be finite and > 0");
  }
  if (!(rail.mass_per_length_kg_per_m > 0.0 && Finite(rail.mass_per_length_kg_per_m))) {
    return fail("rail mass per length must be finite and > 0");
  }
  if (!(track_length_m > 0.0 && Finite(track_length_m))) {
    return fail("track length must be finite and > 0");
  }
  if (!(max_element_length_m > 0.0 && max_element_length_m <= track_length_m)) {
    return fail("max element length must be > 0 and not exceed the track length");
  }
  if (track_length_m / max_element_length_m > kMaxElements) {
    return fail(fmt::format("track length / max element length exceeds {:g} elements",
                            kMaxElements));
  }
  if (!(end_damping_length_m >= 0.0 && end_damping_length_m <= 0.5 * track_length_m)) {
    return fail("end damping length must be in [0, track length / 2]");
  }
  if (!(end_damping_ns_per_m2 >= 0.0 && Finite(end_damping_ns_per_m2))) {
    return fail("end damping must be finite and >= 0");
  }
  if (!(min_rcond >= 0.0 && min_rcond < 1.0)) return fail("min_rcond must be in [0, 1)");
  const double half = 0.5 * track_length_m + NodeTolerance(track_length_m);
  for (double x : node_points_x_m) {
    if (!(std::abs(x) <= half)) {
      return fail(fmt::format("node point x = {:g} m lies outside the track [{:g}, {:g}] m", x,
                              -0.5 * track_length_m, 0.5 * track_length_m));
    }
  }
  switch (support) {
    case Support::kDiscrete: {
      const LayeredSupport& s = discrete;
      if (!(s.spacing_m > 0.0 && s.spacing_m <= track_length_m)) {
        return fail("support spacing must be > 0 and not exceed the track length");
      }
      if (!Finite(support_offset_m)) return fail("support offset must be finite");
      if (!(s.pad_stiffness_n_per_m > 0.0 && Finite(s.pad_stiffness_n_per_m))) {
        return fail("pad stiffness must be finite and > 0");
      }
      if (!(s.ballast_stiffness_n_per_m > 0.0 && Finite(s.ballast_stiffness_n_per_m))) {
        return fail("ballast stiffness must be finite and > 0");
      }
      if (!(s.pad_damping_ns_per_m >= 0.0 && Finite(s.pad_damping_ns_per_m))) {
        return fail("pad damping must be finite and >= 0");
      }
      if (!(s.ballast_damping_ns_per_m >= 0.0 && Finite(s.ballast_damping_ns_per_m))) {
        return fail("ballast damping must be finite and >= 0");
      }
      if (!(s.sleeper_mass_kg >= 0.0 && Finite(s.sleeper_mass_kg))) {
        return fail("sleeper mass must be finite and >= 0");
      }
      return true;
    }
    case Support::kContinuous:
      if (!(continuous_stiffness_n_per_m2 >= 0.0 && Finite(continuous_stiffness_n_per_m2))) {
        return fail("continuous foundation stiffness must be finite and >= 0");
      }
      if (!(continuous_damping_ns_per_m2 >= 0.0 && Finite(continuous_damping_ns_per_m2))) {
        return fail("continuous foundation damping must be finite and >= 0");
      }
      return true;
  }
  return fail("unknown support type");
}

DiscreteRailModel::DiscreteRailModel(const DiscreteRailOptions& options) : options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("DiscreteRailOptions: " + why);
  const double length = options.track_length_m;
  const double half = 0.5 * length;
  const double tol = NodeTolerance(length);
  const bool discrete = options.support == DiscreteRailOptions::Support::kDiscrete;

  // Breakpoints: the track ends, the supports and the requested node points.
  std::vector<double> breaks{-half, half};
  if (discrete) {
    const double d = options.discrete.spacing_m;
    const double offset = options.support_offset_m;
    const double j0 = std::ceil((-half - tol - offset) / d);
    const double j1 = std::floor((half + tol - offset) / d);
    for (double j = j0; j <= j1; j += 1.0) {
      support_x_m_.push_back(std::clamp(offset + j * d, -half, half));
    }
    breaks.insert(breaks.end(), support_x_m_.begin(), support_x_m_.end());
  }
  for (double x : options.node_points_x_m) breaks.push_back(std::clamp(x, -half, half));
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> merged;
  for (double x : breaks) {
    if (merged.empty() || x - merged.back() > tol) merged.push_back(x);
  }
  merged.back() = half;

  // Each interval in equal elements no longer than h_max.
  const double h_max = options.max_element_length_m;
  node_x_m_.push_back(merged.front());
  for (size_t k = 0; k + 1 < merged.size(); ++k) {
    const double a = merged[k], b = merged[k + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / h_max - 1e-9)));
    for (int i = 1; i < n; ++i) node_x_m_.push_back(a + (b - a) * i / n);
    node_x_m_.push_back(b);
  }

  const int num_nodes = static_cast<int>(node_x_m_.size());
  const int num_rail_dofs = 2 * num_nodes;
  const int n = num_rail_dofs + static_cast<int>(support_x_m_.size());
  const double ei = options.rail.bending_stiffness_n_m2;
  const double m = options.rail.mass_per_length_kg_per_m;
  const double s = discrete ? 0.0 : options.continuous_stiffness_n_per_m2;
  const double c = discrete ? 0.0 : options.continuous_damping_ns_per_m2;
  const double ramp = options.end_damping_length_m;
  const double c_end = options.end_damping_ns_per_m2;

  Triplets tm, tc, tk;
  for (int e = 0; e + 1 < num_nodes; ++e) {
    const double h = node_x_m_[e + 1] - node_x_m_[e];
    const double mid = 0.5 * (node_x_m_[e] + node_x_m_[e + 1]);
    const Eigen::Matrix4d shape = ShapeProduct(h);
    double c_e = c;
    if (ramp > 0.0 && c_end > 0.0) {
      const double r = (std::abs(mid) - (half - ramp)) / ramp;
      if (r > 0.0) c_e += c_end * std::min(r, 1.0) * std::min(r, 1.0);
    }
    AddElement(m * shape, 2 * e, &tm);
    AddElement(ei * BendingStiffness(h) + s * shape, 2 * e, &tk);
    if (c_e != 0.0) AddElement(c_e * shape, 2 * e, &tc);
  }
  // Sleeper j: pad between rail deflection and sleeper, ballast from sleeper to ground.
  const LayeredSupport& ls = options.discrete;
  for (size_t j = 0; j < support_x_m_.size(); ++j) {
    const auto it = std::lower_bound(node_x_m_.begin(), node_x_m_.end(), support_x_m_[j] - tol);
    const int w = 2 * static_cast<int>(it - node_x_m_.begin());
    const int q = num_rail_dofs + static_cast<int>(j);
    AddLink(w, q, ls.pad_stiffness_n_per_m, &tk);
    AddLink(w, q, ls.pad_damping_ns_per_m, &tc);
    tk.emplace_back(q, q, ls.ballast_stiffness_n_per_m);
    if (ls.ballast_damping_ns_per_m != 0.0) tc.emplace_back(q, q, ls.ballast_damping_ns_per_m);
    if (ls.sleeper_mass_kg != 0.0) tm.emplace_back(q, q, ls.sleeper_mass_kg);
  }
  mass_.resize(n, n);
  damping_.resize(n, n);
  stiffness_.resize(n, n);
  mass_.setFromTriplets(tm.begin(), tm.end());
  damping_.setFromTriplets(tc.begin(), tc.end());
  stiffness_.setFromTriplets(tk.begin(), tk.end());
}

ReceptanceResult DiscreteRailModel::Receptances(const std::vector<double>& points_x_m,
                                                double omega_rad_s) const {
  if (!Finite(omega_rad_s)) {
    throw std::invalid_argument("DiscreteRailModel::Receptances: ω must be finite");
  }
  const int n = num_dofs();
  const int np = static_cast<int>(points_x_m.size());
  const double half = 0.5 * options_.track_length_m;
  const double tol = NodeTolerance(options_.track_length_m);

  // Consistent load vectors of unit forces (also the output interpolation): b = N(x)ᵀ.
  Eigen::MatrixXcd b = Eigen::MatrixXcd::Zero(n, np);
  for (int p = 0; p < np; ++p) {
    const double x = points_x_m[p];
    if (!(std::abs(x) <= half + tol)) {
      throw std::invalid_argument(fmt::format(
          "DiscreteRailModel::Receptances: point x = {:g} m lies outside the track [{:g}, {:g}] m",
          x, -half, half));
    }
    auto it = std::lower_bound(node_x_m_.begin(), node_x_m_.end(), x - tol);
    if (it == node_x_m_.end()) --it;
    const int i = static_cast<int>(it - node_x_m_.begin());
    if (std::abs(*it - x) <= tol) {
      b(2 * i, p) = 1.0;
      continue;
    }
    const double x1 = node_x_m_[i - 1];  // x1 < x < x2 = node_x_m_[i]
    const double h = node_x_m_[i] - x1;
    const double xi = (x - x1) / h;
    b(2 * i - 2, p) = 1.0 - 3 * xi * xi + 2 * xi * xi * xi;
    b(2 * i - 1, p) = h * (xi - 2 * xi * xi + xi * xi * xi);
    b(2 * i, p) = 3 * xi * xi - 2 * xi * xi * xi;
    b(2 * i + 1, p) = h * (-xi * xi + xi * xi * xi);
  }

  // D(ω) = K + iωC − ω²M in CSC form with SuiteSparse_long indices (packed complex values).
  using SparseZ = Eigen::SparseMatrix<Complex, Eigen::ColMajor, SuiteSparse_long>;
  const double w = omega_rad_s;
  SparseZ d = stiffness_.cast<Complex>() + Complex(0.0, w) * damping_.cast<Complex>() -
              (w * w) * mass_.cast<Complex>();
  d.makeCompressed();
  const SuiteSparse_long* ap = d.outerIndexPtr();
  const SuiteSparse_long* ai = d.innerIndexPtr();
  const double* ax = reinterpret_cast<const double*>(d.valuePtr());

  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_zl_defaults(control);
  auto singular = [&](const std::string& what) {
    ReceptanceResult r;
    r.status = core::SolveStatus::kSingular;
    r.message = fmt::format("DiscreteRailModel: UMFPACK: dynamic stiffness K + iωC − ω²M {} at "
                            "ω = {:.6g} rad/s (f = {:.6g} Hz)",
                            what, w, w / (2 * M_PI));
    return r;
  };
  void* symbolic_raw = nullptr;
  SuiteSparse_long status =
      umfpack_zl_symbolic(n, n, ap, ai, ax, nullptr, &symbolic_raw, control, info);
  std::unique_ptr<void, SymbolicDeleter> symbolic(symbolic_raw);
  if (status != UMFPACK_OK) return singular(fmt::format("symbolic analysis failed (status {})", status));
  void* numeric_raw = nullptr;
  status = umfpack_zl_numeric(ap, ai, ax, nullptr, symbolic.get(), &numeric_raw, control, info);
  std::unique_ptr<void, NumericDeleter> numeric(numeric_raw);
  const double rcond = info[UMFPACK_RCOND];
  if (status == UMFPACK_WARNING_singular_matrix) return singular("is singular");
  if (status != UMFPACK_OK) return singular(fmt::format("factorisation failed (status {})", status));
  if (!(rcond >= options_.min_rcond)) {
    return singular(fmt::format("is singular (reciprocal condition estimate {:.3g})", rcond));
  }

  Eigen::MatrixXcd x(n, np);
  for (int p = 0; p < np; ++p) {
    status = umfpack_zl_solve(UMFPACK_A, ap, ai, ax, nullptr,
                              reinterpret_cast<double*>(x.col(p).data()), nullptr,
                              reinterpret_cast<const double*>(b.col(p).data()), nullptr,
                              numeric.get(), control, info);
    if (status != UMFPACK_OK) return singular(fmt::format("solve failed (status {})", status));
  }
  ReceptanceResult r;
  r.h = b.transpose() * x;
  if (!r.h.real().allFinite() || !r.h.imag().allFinite()) return singular("gives a non-finite solution");
  return r;
}

}  // namespace railfreq::track
