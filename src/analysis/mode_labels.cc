#include "railfreq/analysis/mode_labels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <functional>
#include <limits>
#include <iterator>
#include <map>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace railfreq::analysis {
namespace {

using model::Axis;

constexpr double kSingleShare = 0.8;      // one body (or one bogie's wheelsets) "holds" the group
constexpr double kMixedGroupShare = 0.5;  // below this the second group is named too
constexpr double kKinematicShare = 0.5;   // lateral + yaw of the wheelsets
constexpr double kPureRollLateral = 0.05; // lateral energy / (lateral + roll) for "roll"
// Roots within this fraction of |λ| are one repeated root (round-off of a dense
// eigensolver is ~1e-13 |λ|; the pairs of identical bogies agree to ~1e-12).
constexpr double kRepeatedRootTol = 1e-6;
// Shapes of a repeated root whose remaining component is below this fraction of the largest
// are dependent (the eigensolver returned one direction twice).
constexpr double kRankTol = 1e-6;

constexpr int kNumAxes = 6;

void Validate(const Mode& mode, const ModeLabeling& info) {
  if (static_cast<std::size_t>(mode.shape.size()) != info.dofs.size()) {
    throw std::invalid_argument(fmt::format("mode labels: shape has {} components but {} DOFs",
                                            mode.shape.size(), info.dofs.size()));
  }
  const int num_bodies = static_cast<int>(info.bodies.size());
  for (std::size_t i = 0; i < info.dofs.size(); ++i) {
    const int b = info.dofs[i].body;
    if (b < -1 || b >= num_bodies) {
      throw std::invalid_argument(
          fmt::format("mode labels: DOF {} names body {} of {}", i, b, num_bodies));
    }
  }
}

/// Unsorted shares per DOF (all 0 when there is no kinetic energy).
std::vector<double> Shares(const Mode& mode, const Eigen::MatrixXd& mass, const ModeLabeling& info) {
  Validate(mode, info);
  if (mass.rows() != mass.cols() || mass.rows() != mode.shape.size()) {
    throw std::invalid_argument(fmt::format(
        "mode labels: mass matrix is {}x{} for a shape of {} components", mass.rows(),
        mass.cols(), mode.shape.size()));
  }
  // M φ as two real products (no complex copy of M: this runs for every mode at every
  // sweep speed).
  const Eigen::VectorXd m_re = mass * mode.shape.real();
  const Eigen::VectorXd m_im = mass * mode.shape.imag();
  const Eigen::Index n = mode.shape.size();
  std::vector<double> e(static_cast<std::size_t>(n), 0.0);
  double total = 0.0, scale = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if ((mass.col(i).array() == 0.0).all()) continue;  // massless DOF (M symmetric)
    const std::complex<double> m_phi_i(m_re(i), m_im(i));
    e[i] = (std::conj(mode.shape(i)) * m_phi_i).real();
    total += e[i];
    scale += std::abs(std::conj(mode.shape(i)) * m_phi_i);
  }
  if (!(total > 1e-14 * scale) || !std::isfinite(total)) {
    std::fill(e.begin(), e.end(), 0.0);
    return e;
  }
  for (double& v : e) v /= total;
  return e;
}

/// A motion of a body: a rigid axis, or the k-th modal coordinate (flex ≥ 0).
struct Motion {
  int axis = -1;   // 0..5, or −1 for a modal coordinate
  int flex = -1;   // 0-based index among the body's non-rigid DOFs
  double energy = 0.0;
};

std::string MotionName(const Motion& m) {
  if (m.axis < 0) return fmt::format("flexible mode {}", m.flex + 1);
  switch (static_cast<Axis>(m.axis)) {
    case Axis::kX: return "longitudinal";
    case Axis::kY: return "lateral";
    case Axis::kZ: return "bounce";
    case Axis::kRoll: return "roll";
    case Axis::kPitch: return "pitch";
    case Axis::kYaw: return "yaw";
  }
  return "motion";
}

/// Energy of one body per rigid axis and per modal coordinate.
struct BodyEnergy {
  std::array<double, kNumAxes> axis{};
  std::vector<double> flex;
  double total = 0.0;
};

struct Analysis {
  const Mode& mode;
  const ModeLabeling& info;
  std::vector<double> shares;        // per DOF
  std::vector<BodyEnergy> bodies;    // per body

  Analysis(const Mode& m, const Eigen::MatrixXd& mass, const ModeLabeling& i)
      : mode(m), info(i), shares(Shares(m, mass, i)), bodies(i.bodies.size()) {
    std::vector<int> flex_count(info.bodies.size(), 0);
    for (std::size_t d = 0; d < info.dofs.size(); ++d) {
      const LabelDof& dof = info.dofs[d];
      if (dof.body < 0) continue;
      BodyEnergy& be = bodies[dof.body];
      if (dof.rigid) {
        be.axis[static_cast<int>(dof.axis)] += shares[d];
      } else {
        const int k = flex_count[dof.body]++;
        if (static_cast<int>(be.flex.size()) <= k) be.flex.resize(k + 1, 0.0);
        be.flex[k] += shares[d];
      }
      be.total += shares[d];
    }
  }

  /// The DOF of `body` carrying motion `m`, or −1.
  int DofFor(int body, const Motion& m) const {
    int flex = 0;
    for (std::size_t d = 0; d < info.dofs.size(); ++d) {
      const LabelDof& dof = info.dofs[d];
      if (dof.body != body) continue;
      if (dof.rigid && m.axis >= 0 && static_cast<int>(dof.axis) == m.axis) return static_cast<int>(d);
      if (!dof.rigid && m.axis < 0 && flex++ == m.flex) return static_cast<int>(d);
    }
    return -1;
  }

  /// Sum of the body energies of `members`.
  BodyEnergy Sum(const std::vector<int>& members) const {
    BodyEnergy s;
    for (int b : members) {
      for (int a = 0; a < kNumAxes; ++a) s.axis[a] += bodies[b].axis[a];
      if (s.flex.size() < bodies[b].flex.size()) s.flex.resize(bodies[b].flex.size(), 0.0);
      for (std::size_t k = 0; k < bodies[b].flex.size(); ++k) s.flex[k] += bodies[b].flex[k];
      s.total += bodies[b].total;
    }
    return s;
  }

  double Total(const std::vector<int>& members) const {
    double t = 0.0;
    for (int b : members) t += bodies[b].total;
    return t;
  }

  /// The member holding ≥ kSingleShare of the members' energy, or −1.
  int Single(const std::vector<int>& members) const {
    const double total = Total(members);
    if (!(total > 0.0)) return -1;
    for (int b : members) {
      if (bodies[b].total >= kSingleShare * total) return b;
    }
    return -1;
  }

  /// Sign of Re(φ_a conj(φ_b)) ≥ 0 as "in phase"; empty if a DOF is missing.
  std::string Phase(int dof_a, int dof_b) const {
    if (dof_a < 0 || dof_b < 0) return "";
    const double p = (mode.shape(dof_a) * std::conj(mode.shape(dof_b))).real();
    return p >= 0.0 ? "in phase" : "out of phase";
  }
};

/// Largest-energy motion (first axis wins ties; modal coordinates after the axes).
Motion Dominant(const BodyEnergy& e, const std::vector<int>& skip_axes = {}) {
  Motion best;
  best.energy = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < kNumAxes; ++a) {
    if (std::find(skip_axes.begin(), skip_axes.end(), a) != skip_axes.end()) continue;
    if (e.axis[a] > best.energy) best = Motion{a, -1, e.axis[a]};
  }
  for (std::size_t k = 0; k < e.flex.size(); ++k) {
    if (e.flex[k] > best.energy) best = Motion{-1, static_cast<int>(k), e.flex[k]};
  }
  return best;
}

struct GroupLabel {
  std::string full;
  std::string brief;  // for the brackets
  int phase_a = -1, phase_b = -1;   // the DOFs whose relative phase `full` names, or −1
};

std::vector<int> Members(const ModeLabeling& info, BodyRole role) {
  std::vector<int> m;
  for (std::size_t b = 0; b < info.bodies.size(); ++b) {
    if (info.bodies[b].role == role) m.push_back(static_cast<int>(b));
  }
  // Front first: by ordinal, then by index.
  std::stable_sort(m.begin(), m.end(), [&](int a, int b) {
    return info.bodies[a].ordinal < info.bodies[b].ordinal;
  });
  return m;
}

GroupLabel CarBodyLabel(const Analysis& an, const std::vector<int>& cars) {
  int car = cars.front();
  for (int b : cars) {
    if (an.bodies[b].total > an.bodies[car].total) car = b;
  }
  const std::string who =
      cars.size() > 1 ? fmt::format("car body {}", an.info.bodies[car].ordinal) : "car body";
  const BodyEnergy& e = an.bodies[car];
  const int y = static_cast<int>(Axis::kY), roll = static_cast<int>(Axis::kRoll);
  const double pair = e.axis[y] + e.axis[roll];
  const Motion other = Dominant(e, {y, roll});
  std::string motion;
  if (pair > 0.0 && pair > other.energy) {
    const int y_dof = an.DofFor(car, Motion{y, -1, 0.0});
    const int roll_dof = an.DofFor(car, Motion{roll, -1, 0.0});
    if (roll_dof < 0 || an.mode.shape(roll_dof) == std::complex<double>(0.0, 0.0)) {
      motion = "lateral";
    } else if (y_dof < 0 || e.axis[y] < kPureRollLateral * pair) {
      motion = "roll";
    } else {
      const double h = RollCentreHeightAboveCom(an.mode, an.info, car);
      motion = h < 0.0 ? "lower sway" : h > 0.0 ? "upper sway" : "roll";
    }
  } else {
    motion = MotionName(other);
  }
  const std::string label = who + " " + motion;
  return {label, label};
}

GroupLabel BogieLabel(const Analysis& an, const std::vector<int>& bogies) {
  if (const int single = an.Single(bogies); single >= 0) {
    const std::string label = fmt::format("bogie {} {}", an.info.bodies[single].ordinal,
                                          MotionName(Dominant(an.bodies[single])));
    return {label, label};
  }
  const Motion motion = Dominant(an.Sum(bogies));
  const std::string name = MotionName(motion);
  if (bogies.size() == 2) {
    const int a = an.DofFor(bogies[0], motion), b = an.DofFor(bogies[1], motion);
    const std::string phase = an.Phase(a, b);
    if (!phase.empty()) return {"bogie " + name + ", " + phase, "bogie " + name, a, b};
  }
  return {"bogies " + name, "bogies " + name};
}

// Wheelsets per bogie (front first, as `wheelsets` is).
std::map<int, std::vector<int>> ByBogie(const Analysis& an, const std::vector<int>& wheelsets) {
  std::map<int, std::vector<int>> by_bogie;
  for (int w : wheelsets) {
    if (an.info.bodies[w].bogie > 0) by_bogie[an.info.bodies[w].bogie].push_back(w);
  }
  return by_bogie;
}

// The bogie whose wheelsets hold ≥ kSingleShare of the wheelsets' energy, or 0.
int BogieHolding(const Analysis& an, const std::vector<int>& wheelsets, double total) {
  for (const auto& [bogie, members] : ByBogie(an, wheelsets)) {
    if (an.Total(members) >= kSingleShare * total) return bogie;
  }
  return 0;
}

GroupLabel WheelsetLabel(const Analysis& an, const std::vector<int>& wheelsets) {
  const BodyEnergy sum = an.Sum(wheelsets);
  const int single = an.Single(wheelsets);
  const double pair = sum.axis[static_cast<int>(Axis::kY)] + sum.axis[static_cast<int>(Axis::kYaw)];
  if (!(sum.total > 0.0) || pair < kKinematicShare * sum.total) {
    std::string label =
        single >= 0 ? fmt::format("wheelset {} {}", an.info.bodies[single].ordinal,
                                  MotionName(Dominant(an.bodies[single])))
                    : "wheelsets " + MotionName(Dominant(sum));
    if (single < 0) {
      if (const int bogie = BogieHolding(an, wheelsets, sum.total); bogie > 0) {
        label = fmt::format("bogie {} wheelsets {}", bogie, MotionName(Dominant(sum)));
      }
    }
    return {label, label};
  }
  if (single >= 0) {
    const int n = an.info.bodies[single].ordinal;
    return {fmt::format("wheelset {} kinematic (hunting)", n), fmt::format("wheelset {} kinematic", n)};
  }
  if (const int bogie = BogieHolding(an, wheelsets, sum.total); bogie > 0) {
    return {fmt::format("bogie {} wheelsets kinematic (hunting)", bogie),
            fmt::format("bogie {} wheelsets kinematic", bogie)};
  }
  const std::map<int, std::vector<int>> by_bogie = ByBogie(an, wheelsets);
  if (by_bogie.size() == 2) {
    const std::vector<int>& front = by_bogie.begin()->second;
    const std::vector<int>& rear = std::next(by_bogie.begin())->second;
    // Highest-energy DOF of the front bogie's wheelsets, and its counterpart.
    int best_dof = -1;
    std::size_t position = 0;
    for (std::size_t p = 0; p < front.size(); ++p) {
      for (std::size_t d = 0; d < an.info.dofs.size(); ++d) {
        if (an.info.dofs[d].body != front[p]) continue;
        if (best_dof < 0 || an.shares[d] > an.shares[best_dof]) {
          best_dof = static_cast<int>(d);
          position = p;
        }
      }
    }
    std::string phase;
    int counterpart = -1;
    if (best_dof >= 0 && position < rear.size() && an.info.dofs[best_dof].rigid) {
      const Motion m{static_cast<int>(an.info.dofs[best_dof].axis), -1, 0.0};
      counterpart = an.DofFor(rear[position], m);
      phase = an.Phase(best_dof, counterpart);
    }
    if (!phase.empty()) {
      return {"wheelsets kinematic (hunting), bogies " + phase, "wheelsets kinematic", best_dof,
              counterpart};
    }
  }
  return {"wheelsets kinematic (hunting)", "wheelsets kinematic"};
}

GroupLabel OtherLabel(const Analysis& an, int body) {
  const std::string label =
      an.info.bodies[body].name + " " + MotionName(Dominant(an.bodies[body]));
  return {label, label};
}

/// Two roots equal within round-off: a repeated root, whose modes span one eigenspace.
bool IsRepeatedRoot(const Mode& a, const Mode& b) {
  const double scale = std::max(std::abs(a.eigenvalue), std::abs(b.eigenvalue));
  return std::abs(a.eigenvalue - b.eigenvalue) <= kRepeatedRootTol * scale;
}

/// True if the labels at `indices` are pairwise different.
bool Distinct(const std::vector<std::string>& labels, const std::vector<std::size_t>& indices) {
  for (std::size_t a = 0; a < indices.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (labels[indices[a]] == labels[indices[b]]) return false;
    }
  }
  return true;
}

/// cos of the phase between the two DOFs a label's phase names: +1 in phase, −1 opposite.
double PhaseCosine(const Mode& mode, const GroupLabel& label) {
  const std::complex<double> a = mode.shape(label.phase_a), b = mode.shape(label.phase_b);
  const double norm = std::abs(a) * std::abs(b);
  return norm > 0.0 ? (a * std::conj(b)).real() / norm : 0.0;
}

/// `label` with its phase qualifier ("in phase" / "out of phase") replaced by `phase`.
std::string WithPhase(std::string label, const std::string& phase) {
  for (const char* q : {"out of phase", "in phase"}) {
    const std::size_t at = label.find(q);
    if (at != std::string::npos) return label.replace(at, std::string(q).size(), phase);
  }
  return label;
}

GroupLabel LabelWithPhase(const Mode& mode, const Eigen::MatrixXd& mass, const ModeLabeling& info);

/// The labels of the group's modes after Gauss–Jordan elimination of their shapes with full
/// pivoting (largest remaining component first): basis vector r has 1 at its pivot DOF and 0
/// at the others' and goes to the mode whose row it came from; "" for modes beyond the rank.
std::vector<std::string> SplitByDominantDofs(const std::vector<Mode>& modes,
                                             const std::vector<std::size_t>& group,
                                             const Eigen::MatrixXd& mass, const ModeLabeling& info) {
  const Eigen::Index k = static_cast<Eigen::Index>(group.size());
  const Eigen::Index n = modes[group[0]].shape.size();
  Eigen::MatrixXcd rows(k, n);
  for (Eigen::Index r = 0; r < k; ++r) rows.row(r) = modes[group[r]].shape.transpose();
  std::vector<Eigen::Index> origin(static_cast<std::size_t>(k));
  for (Eigen::Index r = 0; r < k; ++r) origin[r] = r;
  const double scale = rows.cwiseAbs().maxCoeff();
  std::vector<std::string> out(group.size());
  Eigen::Index rank = 0;
  for (Eigen::Index r = 0; r < k; ++r) {
    Eigen::Index pr = 0, pc = 0;
    const double pivot = rows.bottomRows(k - r).cwiseAbs().maxCoeff(&pr, &pc);
    if (!(pivot > kRankTol * scale)) break;
    rows.row(r).swap(rows.row(r + pr));
    std::swap(origin[r], origin[r + pr]);
    rows.row(r) /= rows(r, pc);
    for (Eigen::Index o = 0; o < k; ++o) {
      if (o != r) rows.row(o) -= rows(o, pc) * rows.row(r);
    }
    rank = r + 1;
  }
  for (Eigen::Index r = 0; r < rank; ++r) {
    Mode basis = modes[group[origin[r]]];
    basis.shape = rows.row(r).transpose();
    out[origin[r]] = LabelMode(basis, mass, info);
  }
  return out;
}

}  // namespace

std::vector<EnergyShare> KineticEnergyDistribution(const Mode& mode, const Eigen::MatrixXd& mass,
                                                   const ModeLabeling& info) {
  const std::vector<double> shares = Shares(mode, mass, info);
  std::vector<EnergyShare> out;
  out.reserve(shares.size());
  for (std::size_t d = 0; d < shares.size(); ++d) {
    const LabelDof& dof = info.dofs[d];
    out.push_back(EnergyShare{dof.body >= 0 ? info.bodies[dof.body].name : dof.name, dof.axis,
                              shares[d], static_cast<int>(d), dof.rigid});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const EnergyShare& a, const EnergyShare& b) { return a.share > b.share; });
  return out;
}

std::string LabelMode(const Mode& mode, const Eigen::MatrixXd& mass, const ModeLabeling& info) {
  return LabelWithPhase(mode, mass, info).full;
}

std::vector<std::string> LabelModes(const std::vector<Mode>& modes, const Eigen::MatrixXd& mass,
                                    const ModeLabeling& info) {
  std::vector<GroupLabel> labels;
  labels.reserve(modes.size());
  for (const Mode& m : modes) labels.push_back(LabelWithPhase(m, mass, info));
  std::vector<std::string> out;
  for (const GroupLabel& l : labels) out.push_back(l.full);
  std::vector<bool> done(modes.size(), false);
  for (std::size_t i = 0; i < modes.size(); ++i) {
    if (done[i]) continue;
    std::vector<std::size_t> group{i};
    for (std::size_t j = i + 1; j < modes.size(); ++j) {
      if (!done[j] && IsRepeatedRoot(modes[i], modes[j])) group.push_back(j);
    }
    for (std::size_t k : group) done[k] = true;
    if (Distinct(out, group)) continue;   // a repeated root whose modes are told apart
    const std::size_t j = group.size() == 2 ? group[1] : i;
    if (j != i && out[i] == out[j] && labels[i].phase_a >= 0 && labels[j].phase_a >= 0) {
      // A pair of one repeated root spans the in-phase and the out-of-phase motion: the
      // one whose phase DOFs move closer to in phase is "in phase", the other "out of phase".
      const bool i_in = PhaseCosine(modes[i], labels[i]) >= PhaseCosine(modes[j], labels[j]);
      out[i] = WithPhase(out[i], i_in ? "in phase" : "out of phase");
      out[j] = WithPhase(out[j], i_in ? "out of phase" : "in phase");
      if (out[i] != out[j]) continue;
    }
    // Else the eigenspace's basis with one unit component per mode (the DOFs its motion
    // reaches most, zero in the others): each basis vector names its own motion.
    const std::vector<std::string> split = SplitByDominantDofs(modes, group, mass, info);
    std::vector<std::size_t> all(group.size());
    for (std::size_t k = 0; k < group.size(); ++k) all[k] = k;
    const bool split_distinct =
        Distinct(split, all) &&
        std::none_of(split.begin(), split.end(), [](const std::string& l) { return l.empty(); });
    for (std::size_t k = 0; k < group.size(); ++k) {
      out[group[k]] = split_distinct
                          ? split[k]
                          : out[group[k]] + fmt::format(" ({} of {})", k + 1, group.size());
    }
  }
  return out;
}

namespace {

GroupLabel LabelWithPhase(const Mode& mode, const Eigen::MatrixXd& mass, const ModeLabeling& info) {
  const Analysis an(mode, mass, info);

  struct Group {
    double energy;
    std::function<GroupLabel()> label;
  };
  std::vector<Group> groups;
  const auto add_role = [&](BodyRole role, GroupLabel (*make)(const Analysis&, const std::vector<int>&)) {
    std::vector<int> members = Members(info, role);
    if (members.empty()) return;
    const double energy = an.Total(members);
    groups.push_back({energy, [&an, members, make]() { return make(an, members); }});
  };
  add_role(BodyRole::kCarBody, &CarBodyLabel);
  add_role(BodyRole::kBogie, &BogieLabel);
  add_role(BodyRole::kWheelset, &WheelsetLabel);
  for (std::size_t b = 0; b < info.bodies.size(); ++b) {
    if (info.bodies[b].role != BodyRole::kOther) continue;
    const int body = static_cast<int>(b);
    groups.push_back({an.bodies[b].total, [&an, body]() { return OtherLabel(an, body); }});
  }
  std::stable_sort(groups.begin(), groups.end(),
                   [](const Group& a, const Group& b) { return a.energy > b.energy; });
  if (groups.empty() || !(groups.front().energy > 0.0)) return {"first-order state", "first-order state"};

  GroupLabel label = groups[0].label();
  if (groups[0].energy < kMixedGroupShare && groups.size() > 1 && groups[1].energy > 0.0) {
    label.full += " (with " + groups[1].label().brief + ")";
  }
  return label;
}

}  // namespace

double RollCentreHeightAboveCom(const Mode& mode, const ModeLabeling& info, int body) {
  Validate(mode, info);
  if (body < 0 || body >= static_cast<int>(info.bodies.size())) {
    throw std::invalid_argument(fmt::format("RollCentreHeightAboveCom: body {} of {}", body,
                                            info.bodies.size()));
  }
  int y_dof = -1, roll_dof = -1;
  for (std::size_t d = 0; d < info.dofs.size(); ++d) {
    const LabelDof& dof = info.dofs[d];
    if (dof.body != body || !dof.rigid) continue;
    if (dof.axis == Axis::kY && y_dof < 0) y_dof = static_cast<int>(d);
    if (dof.axis == Axis::kRoll && roll_dof < 0) roll_dof = static_cast<int>(d);
  }
  if (y_dof < 0 || roll_dof < 0) return std::numeric_limits<double>::quiet_NaN();
  const std::complex<double> y = mode.shape(y_dof), theta = mode.shape(roll_dof);
  const double theta2 = std::norm(theta);
  if (theta2 == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return (y * std::conj(theta)).real() / theta2;
}

std::vector<LabelDof> LabelDofsFrom(const std::vector<model::Dof>& dofs) {
  std::vector<LabelDof> out;
  out.reserve(dofs.size());
  for (const model::Dof& d : dofs) {
    out.push_back(LabelDof{d.body, d.axis, d.kind == model::DofKind::kRigid, d.name});
  }
  return out;
}

void AssignOrdinals(std::vector<LabelBody>* bodies) {
  std::vector<LabelBody>& b = *bodies;
  for (BodyRole role : {BodyRole::kCarBody, BodyRole::kBogie, BodyRole::kWheelset, BodyRole::kOther}) {
    std::vector<int> members;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (b[i].role == role) members.push_back(static_cast<int>(i));
    }
    std::stable_sort(members.begin(), members.end(),
                     [&](int i, int j) { return b[i].x_m > b[j].x_m; });
    for (std::size_t k = 0; k < members.size(); ++k) b[members[k]].ordinal = static_cast<int>(k) + 1;
  }
  for (LabelBody& w : b) {
    if (w.role != BodyRole::kWheelset) continue;
    w.bogie = 0;
    double best = std::numeric_limits<double>::infinity();
    for (const LabelBody& g : b) {
      if (g.role != BodyRole::kBogie) continue;
      const double dx = std::abs(g.x_m - w.x_m);
      if (dx < best) {
        best = dx;
        w.bogie = g.ordinal;
      }
    }
  }
}

}  // namespace railfreq::analysis
