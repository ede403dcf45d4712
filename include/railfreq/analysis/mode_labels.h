#pragma once
/// Names for the modes of a vehicle ("car body lower sway", "bogie 1 wheelsets kinematic
/// (hunting)", …) from the distribution of their kinetic energy over the bodies and axes.
///
/// Kinetic-energy share of DOF i in a mode of shape φ and mass matrix M:
///   e_i = Re(conj(φ_i) (M φ)_i),   share_i = e_i / Σ_j e_j,
/// so the shares sum to 1 (Σ e_i = φᴴ M φ ≥ 0); a DOF whose row of M is zero (massless
/// internal node) has share 0. With a non-diagonal M a share may be slightly negative.
///
/// Labelling rules (LabelMode):
///  1. The energy is grouped by role: car bodies, bogies (frames), wheelsets, and each
///     kOther body on its own. The group with the largest share names the mode. If that
///     group holds less than 50 % of the total energy, the second group's short label is
///     appended in brackets: "car body yaw (with bogie yaw)".
///  2. Motions by axis: x "longitudinal", y "lateral", z "bounce", roll "roll", pitch
///     "pitch", yaw "yaw"; a modal coordinate k of a body (k-th non-rigid DOF of the
///     body) "flexible mode k". Within a group the dominant motion is the axis with the
///     largest energy, except for the pairs below.
///  3. Car body (the highest-energy car body; named "car body N" when there are several):
///     lateral + roll energy taken together as one "sway" motion; when it beats every
///     other axis:
///       - roll centre h_rc = Re(y·conj(θ)) / |θ|² (m above the CoM; a point at height h
///         above the CoM moves laterally by y − hθ, θ roll about +x);
///       - lateral energy < 5 % of the pair's: "car body roll" (roll about the CoM);
///       - otherwise h_rc < 0 (roll centre below the CoM, "lower centre roll"): "car
///         body lower sway", h_rc > 0 (above): "car body upper sway" (also when roll is
///         small: |h_rc| is then large). For a body on a lateral suspension below its CoM
///         the lower sway is the lower-frequency pair (the roll centre well below the CoM,
///         the top swinging most), as in the usual naming of the two sway modes;
///       - no roll DOF or θ = 0 exactly: "car body lateral".
///     Otherwise "car body bounce" / "pitch" / "yaw" / "longitudinal" / "flexible mode k".
///  4. Bogies: when one bogie holds ≥ 80 % of the bogies' energy, "bogie N <motion>"
///     (its dominant axis). Otherwise the dominant axis of all bogies together and, with
///     exactly two bogies, "bogie <motion>, in phase" if Re(φ_a conj(φ_b)) ≥ 0 for that
///     axis of the two bogies (a the front one), ", out of phase" if < 0; with more than
///     two bogies (or one lacking that axis) "bogies <motion>".
///  5. Wheelsets: when lateral + yaw hold ≥ 50 % of the wheelsets' energy the motion is
///     kinematic: "wheelset N kinematic (hunting)" if one wheelset holds ≥ 80 % of the
///     wheelsets' energy; else "bogie N wheelsets kinematic (hunting)" if the wheelsets of
///     bogie N (LabelBody::bogie) hold ≥ 80 %; else, with exactly two bogies carrying
///     wheelsets, "wheelsets kinematic (hunting), bogies in phase" / "… out of phase" from
///     the sign of Re(φ_a conj(φ_b)) of the highest-energy wheelset DOF of the front bogie
///     (a) and the same axis of the wheelset in the same position of the rear bogie (b);
///     else "wheelsets kinematic (hunting)". Other wheelset motions: "wheelset N <motion>"
///     (one wheelset ≥ 80 %), "bogie N wheelsets <motion>" (the wheelsets of bogie N ≥ 80 %)
///     or "wheelsets <motion>".
///  6. kOther body: "<name> <motion>".
///  7. A mode without kinetic energy (only massless DOFs move): "first-order state".
/// Short labels (for the brackets of rule 1) drop the phase qualifier and "(hunting)".
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/analysis/complex_modes.h"
#include "railfreq/model/dof.h"

namespace railfreq::analysis {

enum class BodyRole { kCarBody, kBogie, kWheelset, kOther };

struct LabelBody {
  std::string name;        ///< e.g. "car", "bogie1.frame"
  BodyRole role = BodyRole::kOther;
  int ordinal = 0;         ///< 1-based among bodies of the same role, front (largest x) first
  int bogie = 0;           ///< for wheelsets: ordinal of the bogie it belongs to (0: none)
  double x_m = 0.0, z_m = 0.0;   ///< centre of mass in the vehicle frame (x forward, z up, m)
};

struct LabelDof {
  int body = -1;                        ///< index into bodies, −1 for massless internal nodes
  model::Axis axis = model::Axis::kZ;   ///< for rigid DOFs
  bool rigid = true;                    ///< false: modal coordinate or internal node
  std::string name;                     ///< optional, e.g. "damper1.node" (named in EnergyShare when body is −1)
};

struct ModeLabeling {
  std::vector<LabelBody> bodies;
  std::vector<LabelDof> dofs;           ///< one per DOF of the mass matrix, in its order
};

/// Fraction of a mode's kinetic energy in one DOF.
struct EnergyShare {
  std::string body;        ///< the body's name (the DOF's name for body −1)
  model::Axis axis;
  double share;            ///< e_i / Σ e_j (dimensionless)
  int dof = -1;            ///< index of the DOF
  bool rigid = true;       ///< LabelDof::rigid of the DOF
};

/// Kinetic-energy distribution of a mode over the DOFs: e_i = Re(conj(φ_i) (M φ)_i),
/// normalised to sum 1 (massless DOFs 0), sorted descending (ties by DOF index). All
/// shares are 0 when φᴴ M φ is 0.
/// @throws std::invalid_argument if M is not square, or the shape, M and info.dofs differ
///         in size, or a DOF names a body out of range.
std::vector<EnergyShare> KineticEnergyDistribution(const Mode& mode, const Eigen::MatrixXd& mass,
                                                   const ModeLabeling& info);

/// The mode's label, from its kinetic-energy distribution (rules in the file comment).
/// @throws std::invalid_argument as KineticEnergyDistribution.
std::string LabelMode(const Mode& mode, const Eigen::MatrixXd& mass, const ModeLabeling& info);

/// The labels of all modes of one system, each as LabelMode, except that the modes of a
/// repeated root (|λ_i − λ_j| ≤ 1e-6 |λ|) are told apart when two share a label: a pair whose
/// label names a phase ("bogie yaw, in phase") gets "in phase" for the mode whose two phase
/// DOFs are nearer in phase (larger cos of their phase difference) and "out of phase" for
/// the other (any two vectors of the eigenspace are eigenvectors: together they span both
/// motions); any other group is labelled on the eigenspace's basis found by Gauss–Jordan
/// elimination of its shapes with full pivoting (each basis vector 1 at its own DOF, 0 at
/// the others' pivots: the five zero roots of a car become "car body longitudinal" and four
/// "wheelset N pitch"), or, when those labels are not distinct, " (k of n)" is appended.
/// @throws std::invalid_argument as KineticEnergyDistribution.
std::vector<std::string> LabelModes(const std::vector<Mode>& modes, const Eigen::MatrixXd& mass,
                                    const ModeLabeling& info);

/// Roll-centre height above the centre of mass of `body` in the mode (m),
///   h_rc = Re(y·conj(θ)) / |θ|²,
/// y and θ the body's lateral and roll shape components. NaN when the body has no
/// lateral or no roll DOF, or θ = 0.
/// @throws std::invalid_argument if body is out of range or the shape and info.dofs differ in size.
double RollCentreHeightAboveCom(const Mode& mode, const ModeLabeling& info, int body);

/// LabelDof list of a Vehicle's DOFs (model::Vehicle::dofs()): body and axis copied,
/// rigid = (kind == kRigid), name copied.
std::vector<LabelDof> LabelDofsFrom(const std::vector<model::Dof>& dofs);

/// Fills LabelBody::ordinal (per role, largest x first, ties by index) and, for wheelsets,
/// LabelBody::bogie (the ordinal of the bogie nearest in x; 0 when there is no bogie).
void AssignOrdinals(std::vector<LabelBody>* bodies);

}  // namespace railfreq::analysis
