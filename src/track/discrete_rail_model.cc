#include "railfreq/track/discrete_rail_model.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <umfpack.h>

#include "track/internal/complex_band_lu.h"


namespace railfreq::track {

namespace {

using Complex = std::complex<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

/// Right-hand sides solved together by the band LU (bounds the load block to 16 n values).
constexpr int kRhsBlock = 16;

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

/// A unit downward force at x as its consistent load vector b = N(x)ᵀ (also the output
/// interpolation): the rail DOFs it touches (w only at a node, else w, θ of both element
/// nodes) and their weights.
struct PointLoad {
  int count = 0;
  int dof[4] = {0, 0, 0, 0};
  double weight[4] = {0, 0, 0, 0};
};

/// @throws std::invalid_argument for a point outside [−L/2, L/2] (± the node tolerance).
std::vector<PointLoad> PointLoads(const std::vector<double>& node_x_m,
                                  const std::vector<double>& points_x_m, double length_m) {
  const double half = 0.5 * length_m;
  const double tol = NodeTolerance(length_m);
  std::vector<PointLoad> loads(points_x_m.size());
  for (size_t p = 0; p < points_x_m.size(); ++p) {
    const double x = points_x_m[p];
    if (!(std::abs(x) <= half + tol)) {
      throw std::invalid_argument(fmt::format(
          "DiscreteRailModel::Receptances: point x = {:g} m lies outside the track [{:g}, {:g}] m",
          x, -half, half));
    }
    auto it = std::lower_bound(node_x_m.begin(), node_x_m.end(), x - tol);
    if (it == node_x_m.end()) --it;
    const int i = static_cast<int>(it - node_x_m.begin());
    PointLoad& b = loads[p];
    if (std::abs(*it - x) <= tol) {
      b.count = 1;
      b.dof[0] = 2 * i;
      b.weight[0] = 1.0;
      continue;
    }
    const double x1 = node_x_m[i - 1];  // x1 < x < x2 = node_x_m[i]
    const double h = node_x_m[i] - x1;
    const double xi = (x - x1) / h;
    b.count = 4;
    b.dof[0] = 2 * i - 2, b.weight[0] = 1.0 - 3 * xi * xi + 2 * xi * xi * xi;
    b.dof[1] = 2 * i - 1, b.weight[1] = h * (xi - 2 * xi * xi + xi * xi * xi);
    b.dof[2] = 2 * i, b.weight[2] = 3 * xi * xi - 2 * xi * xi * xi;
    b.dof[3] = 2 * i + 1, b.weight[3] = h * (-xi * xi + xi * xi * xi);
  }
  return loads;
}

/// The message of a failed solve at ω.
ReceptanceResult Singular(const std::string& what, double w) {
  ReceptanceResult r;
  r.status = core::SolveStatus::kSingular;
  r.message = fmt::format("DiscreteRailModel: dynamic stiffness K + iωC − ω²M {} at "
                          "ω = {:.6g} rad/s (f = {:.6g} Hz)",
                          what, w, w / (2 * M_PI));
  return r;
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
      break;
    }
    case Support::kContinuous:
      if (!(continuous_stiffness_n_per_m2 >= 0.0 && Finite(continuous_stiffness_n_per_m2))) {
        return fail("continuous foundation stiffness must be finite and >= 0");
      }
      if (!(continuous_damping_ns_per_m2 >= 0.0 && Finite(continuous_damping_ns_per_m2))) {
        return fail("continuous foundation damping must be finite and >= 0");
      }
      break;
    default:
      return fail("unknown support type");
  }
  if (solver != Solver::kBandLu && solver != Solver::kSparseLu) return fail("unknown solver");
  const double dofs = MaxDofs();
  if (!(dofs <= kMaxDiscreteRailDofs)) {
    return fail(fmt::format(
        "the model would have up to {:.4g} DOFs (track length {:g} m, elements of at most {:g} "
        "m{}), more than the limit of {:g} (about 600 bytes each)",
        dofs, track_length_m, max_element_length_m,
        support == Support::kDiscrete ? fmt::format(", supports every {:g} m", discrete.spacing_m)
                                      : std::string(),
        kMaxDiscreteRailDofs));
  }
  return true;
}

double DiscreteRailOptions::MaxDofs() const {
  // Supports: at most floor(L/d) + 1 positions j d in an interval of length L (+1 for the
  // node tolerance). Breakpoints: the ends, the supports, the node points; each interval
  // between them has ceil(length/h) ≤ length/h + 1 elements.
  const double supports =
      support == Support::kDiscrete ? std::floor(track_length_m / discrete.spacing_m) + 2.0 : 0.0;
  const double intervals = supports + static_cast<double>(node_points_x_m.size()) + 1.0;
  const double elements = track_length_m / max_element_length_m + intervals;
  return 2.0 * (elements + 1.0) + supports;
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

  // Node-by-node order for the band LU: w_i, θ_i, then the sleepers under node i.
  band_index_.assign(n, 0);
  std::vector<int> sleepers_at(num_nodes, 0);
  for (size_t j = 0; j < support_x_m_.size(); ++j) {
    const auto it = std::lower_bound(node_x_m_.begin(), node_x_m_.end(), support_x_m_[j] - tol);
    ++sleepers_at[it - node_x_m_.begin()];
  }
  int next = 0;
  size_t sleeper = 0;
  for (int i = 0; i < num_nodes; ++i) {
    band_index_[2 * i] = next++;
    band_index_[2 * i + 1] = next++;
    for (int k = 0; k < sleepers_at[i]; ++k) {
      band_index_[num_rail_dofs + static_cast<int>(sleeper++)] = next++;
    }
  }
  bandwidth_ = 0;
  for (const Eigen::SparseMatrix<double>* a : {&stiffness_, &damping_, &mass_}) {
    for (int col = 0; col < n; ++col) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(*a, col); it; ++it) {
        bandwidth_ = std::max(bandwidth_, std::abs(band_index_[it.row()] - band_index_[col]));
      }
    }
  }
  const int ldab = 3 * bandwidth_ + 1;
  auto slots = [&](const Eigen::SparseMatrix<double>& a, std::vector<std::size_t>* out) {
    out->reserve(a.nonZeros());
    for (int col = 0; col < n; ++col) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(a, col); it; ++it) {
        const int i = band_index_[it.row()], j = band_index_[col];
        out->push_back(static_cast<std::size_t>(j) * ldab + (2 * bandwidth_ + i - j));
      }
    }
  };
  slots(stiffness_, &slots_k_);
  slots(damping_, &slots_c_);
  slots(mass_, &slots_m_);
}

ReceptanceResult DiscreteRailModel::Receptances(const std::vector<double>& points_x_m,
                                                double omega_rad_s) const {
  return ReceptanceSweep(points_x_m, {omega_rad_s}).front();
}

std::vector<ReceptanceResult> DiscreteRailModel::ReceptanceSweep(
    const std::vector<double>& points_x_m, const std::vector<double>& omegas_rad_s) const {
  for (double w : omegas_rad_s) {
    if (!Finite(w)) throw std::invalid_argument("DiscreteRailModel::Receptances: ω must be finite");
  }
  std::vector<ReceptanceResult> results = options_.solver == DiscreteRailOptions::Solver::kBandLu
                                              ? BandSweep(points_x_m, omegas_rad_s)
                                              : SparseSweep(points_x_m, omegas_rad_s);
  for (size_t k = 0; k < results.size(); ++k) {
    ReceptanceResult& r = results[k];
    if (r.status == core::SolveStatus::kSuccess &&
        (!r.h.real().allFinite() || !r.h.imag().allFinite())) {
      r = Singular("gives a non-finite solution", omegas_rad_s[k]);
    }
  }
  return results;
}

std::vector<ReceptanceResult> DiscreteRailModel::BandSweep(const std::vector<double>& points_x_m,
                                                           const std::vector<double>& omegas) const {
  const std::vector<PointLoad> loads =
      PointLoads(node_x_m_, points_x_m, options_.track_length_m);
  const int n = num_dofs();
  const int np = static_cast<int>(loads.size());
  std::vector<ReceptanceResult> results;
  results.reserve(omegas.size());
  internal::ComplexBandLu lu(n, bandwidth_, bandwidth_);
  Complex* ab = lu.data();
  auto add = [ab](const Eigen::SparseMatrix<double>& a, const std::vector<std::size_t>& slots,
                  Complex factor) {
    const double* v = a.valuePtr();
    for (size_t k = 0; k < slots.size(); ++k) ab[slots[k]] += factor * v[k];
  };
  std::vector<Complex> x;
  for (double w : omegas) {
    lu.SetZero();
    add(stiffness_, slots_k_, 1.0);
    add(damping_, slots_c_, Complex(0.0, w));
    add(mass_, slots_m_, -w * w);
    if (lu.Factorize() > 0) {
      results.push_back(Singular("is singular", w));
      continue;
    }
    const double rcond = lu.DiagonalRatio();
    if (!(rcond >= options_.min_rcond)) {
      results.push_back(
          Singular(fmt::format("is singular (reciprocal condition estimate {:.3g})", rcond), w));
      continue;
    }
    ReceptanceResult& r = results.emplace_back();
    r.h.resize(np, np);
    for (int first = 0; first < np; first += kRhsBlock) {
      const int nb = std::min(kRhsBlock, np - first);
      x.assign(static_cast<std::size_t>(n) * nb, Complex(0.0, 0.0));
      for (int c = 0; c < nb; ++c) {
        const PointLoad& b = loads[first + c];
        for (int e = 0; e < b.count; ++e) {
          x[static_cast<std::size_t>(c) * n + band_index_[b.dof[e]]] = b.weight[e];
        }
      }
      lu.Solve(x.data(), nb);
      for (int c = 0; c < nb; ++c) {
        for (int p = 0; p < np; ++p) {
          Complex sum = 0.0;
          for (int e = 0; e < loads[p].count; ++e) {
            sum += loads[p].weight[e] *
                   x[static_cast<std::size_t>(c) * n + band_index_[loads[p].dof[e]]];
          }
          r.h(p, first + c) = sum;
        }
      }
    }
  }
  return results;
}

std::vector<ReceptanceResult> DiscreteRailModel::SparseSweep(
    const std::vector<double>& points_x_m, const std::vector<double>& omegas) const {
  const std::vector<PointLoad> loads =
      PointLoads(node_x_m_, points_x_m, options_.track_length_m);
  const int n = num_dofs();
  const int np = static_cast<int>(loads.size());
  std::vector<ReceptanceResult> results;
  results.reserve(omegas.size());
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  umfpack_zl_defaults(control);
  // The pattern of D(ω) is the union of those of K, C and M at every ω (Eigen's sparse sum
  // keeps explicit zeros): one symbolic analysis for the sweep.
  std::unique_ptr<void, SymbolicDeleter> symbolic;
  Eigen::VectorXcd b(n), x(n);
  for (double w : omegas) {
    auto singular = [w](const std::string& what) { return Singular("(UMFPACK) " + what, w); };
    // D(ω) = K + iωC − ω²M in CSC form with SuiteSparse_long indices (packed complex values).
    using SparseZ = Eigen::SparseMatrix<Complex, Eigen::ColMajor, SuiteSparse_long>;
    SparseZ d = stiffness_.cast<Complex>() + Complex(0.0, w) * damping_.cast<Complex>() -
                (w * w) * mass_.cast<Complex>();
    d.makeCompressed();
    const SuiteSparse_long* ap = d.outerIndexPtr();
    const SuiteSparse_long* ai = d.innerIndexPtr();
    const double* ax = reinterpret_cast<const double*>(d.valuePtr());
    SuiteSparse_long status = UMFPACK_OK;
    if (!symbolic) {
      void* symbolic_raw = nullptr;
      status = umfpack_zl_symbolic(n, n, ap, ai, ax, nullptr, &symbolic_raw, control, info);
      symbolic.reset(symbolic_raw);
      if (status != UMFPACK_OK) {
        symbolic.reset();
        results.push_back(singular(fmt::format("symbolic analysis failed (status {})", status)));
        continue;
      }
    }
    void* numeric_raw = nullptr;
    status = umfpack_zl_numeric(ap, ai, ax, nullptr, symbolic.get(), &numeric_raw, control, info);
    std::unique_ptr<void, NumericDeleter> numeric(numeric_raw);
    const double rcond = info[UMFPACK_RCOND];
    if (status == UMFPACK_WARNING_singular_matrix) {
      results.push_back(singular("is singular"));
      continue;
    }
    if (status != UMFPACK_OK) {
      results.push_back(singular(fmt::format("factorisation failed (status {})", status)));
      continue;
    }
    if (!(rcond >= options_.min_rcond)) {
      results.push_back(
          singular(fmt::format("is singular (reciprocal condition estimate {:.3g})", rcond)));
      continue;
    }
    ReceptanceResult r;
    r.h.resize(np, np);
    for (int q = 0; q < np && r.status == core::SolveStatus::kSuccess; ++q) {
      b.setZero();
      for (int e = 0; e < loads[q].count; ++e) b[loads[q].dof[e]] = loads[q].weight[e];
      status = umfpack_zl_solve(UMFPACK_A, ap, ai, ax, nullptr,
                                reinterpret_cast<double*>(x.data()), nullptr,
                                reinterpret_cast<const double*>(b.data()), nullptr,
                                numeric.get(), control, info);
      if (status != UMFPACK_OK) {
        r = singular(fmt::format("solve failed (status {})", status));
        break;
      }
      for (int p = 0; p < np; ++p) {
        Complex sum = 0.0;
        for (int e = 0; e < loads[p].count; ++e) sum += loads[p].weight[e] * x[loads[p].dof[e]];
        r.h(p, q) = sum;
      }
    }
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace railfreq::track
