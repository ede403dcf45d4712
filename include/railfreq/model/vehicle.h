#pragma once
/// The constant description of a vehicle: bodies (rigid, optionally with modes),
/// internal nodes, track input points, force elements, gravity and the static state about
/// which the DOFs measure motion. Analyses never mutate it (ARCHITECTURE.md; the Model/Data
/// split of Pinocchio). Elements see their points through Motion() (exact rotations,
/// model/point_motion.h):
///   d_P = t + (R(θ) − I) r + Σ_k ẑ W_k(r_x) e_k,
/// with t, θ the static pose plus the DOFs; Kinematics() is its linear part at the reference
/// configuration, d_P = t + θ × r + Σ_k ẑ W_k e_k, and a track input point j moves by u_j
/// along its direction.
/// Gravity g (m/s², along −z of the track frame) acts on each body's centre of mass, the
/// reference point: Q_z = −m g on a z DOF (on a blocked or prescribed z it goes to the
/// constraint). Rotations about the centre of mass do no work against it; the modes are
/// taken orthogonal to the rigid motion, so gravity does not load them.
/// In a steady curve (SetSteadyCurve, model/steady_curve.h) each body's DOFs measure its
/// motion from its own track frame: Motion() gives the points' displacements in the vehicle
/// frame (exact for translations), AngularMotion() adds the frame's yaw κ x_b, and the body
/// forces become m (a_y, a_z) of the curve at the state's speed (gravity and centrifugal, in
/// the canted track plane) on each body's y and z DOFs.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "railfreq/model/attachment.h"
#include "railfreq/model/body.h"
#include "railfreq/model/dof.h"
#include "railfreq/model/force_element.h"
#include "railfreq/model/point_motion.h"
#include "railfreq/model/steady_curve.h"
#include "railfreq/model/track_input.h"

namespace railfreq::model {

/// d_P = Jq · q + Ju · u (and the same for velocities).
struct PointKinematics {
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jq;  ///< 3 × num_dofs
  Eigen::Matrix<double, 3, Eigen::Dynamic> Ju;  ///< 3 × num_inputs
};

class Vehicle {
 public:
  /// Adds a rigid body with the given active DOFs; returns its index.
  /// @param mass_kg > 0; @param inertia_kg_m2 each ≥ 0, > 0 for an active rotation.
  /// @throws std::invalid_argument on a bad value or a repeated axis.
  int AddRigidBody(const std::string& name, double mass_kg, const Eigen::Vector3d& inertia_kg_m2,
                   const Eigen::Vector3d& position_m, const std::vector<Axis>& dofs);
  /// Sets the off-diagonal inertia-tensor entries of a body (see Body::inertia_products_kg_m2:
  /// I_xy = −∫ x y dm etc., kg·m², about the reference point = centre of mass).
  /// @throws std::invalid_argument if an entry is not finite or the full 3×3 tensor is not
  ///   positive semi-definite (smallest eigenvalue < −1e-12 · largest |eigenvalue|).
  /// @throws std::out_of_range if the body does not exist.
  void SetInertiaProducts(int body, const Eigen::Vector3d& ixy_ixz_iyz);
  /// Adds an elastic mode to a body; returns the new DOF's index.
  /// @throws std::invalid_argument if the generalised mass is not > 0 or the shape is empty.
  int AddMode(int body, BodyMode mode);
  /// Adds a massless scalar internal node (e.g. the joint of a damper in series
  /// with a spring); returns its DOF index.
  int AddInternalNode(const std::string& name, Axis axis);
  /// Adds a track input point; returns the input index. @param direction kZ, kY or kRoll.
  int AddTrackInput(const std::string& name, double x_m, Axis direction);
  /// Prescribes a body axis that is not a DOF: its motion is gain · u_input (e.g. a truck
  /// frame rolling with the track cross-level). Its inertia loads go to the constraint.
  /// @throws std::invalid_argument if the axis is a DOF or the input does not exist.
  void PrescribeAxis(int body, Axis axis, int input, double gain = 1.0);
  void AddElement(std::shared_ptr<const ForceElement> element);
  /// Puts `element` in the place of element i (a variant of the same element).
  /// @throws std::invalid_argument if it is null, std::out_of_range if i is not an element.
  void ReplaceElement(std::size_t i, std::shared_ptr<const ForceElement> element);

  int num_dofs() const { return static_cast<int>(dofs_.size()); }
  int num_inputs() const { return static_cast<int>(inputs_.size()); }
  const std::vector<Dof>& dofs() const { return dofs_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<TrackInput>& inputs() const { return inputs_; }
  const std::vector<std::shared_ptr<const ForceElement>>& elements() const { return elements_; }
  const Body& body(int i) const { return bodies_.at(i); }
  /// Index of the DOF with this name. @throws std::out_of_range if absent.
  int DofIndex(const std::string& name) const;
  /// Global DOF of a body axis, −1 if that axis is not active.
  int BodyDof(int body, Axis axis) const { return bodies_.at(body).dof_index[static_cast<int>(axis)]; }

  /// Linear kinematics of an attachment point at the reference configuration (see the file
  /// comment): what the output points of the linear programs use.
  PointKinematics Kinematics(const Attachment& point) const;
  /// Exact motion of an attachment point at a state (model/point_motion.h); with
  /// with_curvature false the curvature (H, A_q, A_u, θ̇) is left out (curved = false): what
  /// the forces alone need.
  PointMotion Motion(const Attachment& point, const ElementState& state,
                     bool with_curvature = true) const;
  /// The angles θ of a body at a state as a PointMotion (d = θ, v = θ̇, J_q = A_q; not
  /// curved); body −1 is the ground (zero).
  PointMotion AngularMotion(int body, const ElementState& state) const;

  /// Gravity (m/s², ≥ 0; 0 = none, the default). @throws std::invalid_argument if negative
  /// or not finite.
  void SetGravity(double g_mps2);
  double gravity_mps2() const { return gravity_mps2_; }
  /// Sets the static pose of a body (Body::static_pose). @throws std::invalid_argument if not
  /// finite; std::out_of_range for a bad index.
  void SetStaticPose(int body, const Eigen::Matrix<double, 6, 1>& pose);
  /// Sets the static value of an internal node or modal DOF (Dof::static_value).
  /// @throws std::invalid_argument for a rigid DOF or a non-finite value.
  void SetStaticValue(int dof, double value);
  /// Every static pose and value back to zero (the reference configuration).
  void ClearStaticState();
  /// The generalised gravity forces (Q_z = −m g on each z DOF); in a steady curve the body
  /// forces m a_y, m a_z at speed V on each y and z DOF (model/steady_curve.h).
  Eigen::VectorXd GravityForces(double speed_mps = 0.0) const;
  /// With the moving frames of a track layout (ElementState::frames; null: as above): per
  /// body m (a_y, a_z) of its own frame's κ and θ_t (steady_curve.h), and the d'Alembert
  /// loads of the frame's angular acceleration α at the body's reference point r_b =
  /// (0, Y_b, Z_b) above the track centre: −m α × r_b on x, y, z and −I α on the rotations.
  Eigen::VectorXd GravityForces(double speed_mps, const std::vector<CurveBodyFrame>* frames) const;
  /// The inertia loads of the rotation of the bodies' own track frames, ω = V (θ', 0, κ)
  /// (small angles, the frame's yaw about its own normal as everywhere in the curve model):
  /// the Coriolis force −2 m ω × v on the translations and, from Euler's equations in the
  /// body frame with Ω = ω + θ̇, −[ω × I θ̇ + θ̇ × I ω − I (θ̇ × ω)] − ω × I ω on the rotations
  /// (v, θ̇ the body's DOF rates; a wheelset's pitch rate is its spin perturbation, and for
  /// its axisymmetric I this is −ω × I θ̇). Zero on straight track. They are linear in q̇:
  /// f += G q̇ + f_0 with G = FrameInertialRateJacobian, which the linearizer adds to −C.
  void AddFrameInertialForces(const ElementState& state, Eigen::VectorXd* f) const;
  /// G = ∂f/∂q̇ of AddFrameInertialForces (num_dofs × num_dofs).
  Eigen::MatrixXd FrameInertialRateJacobian(const ElementState& state) const;
  /// The track frame of a body at a state: (*state.frames)[body] when given, else
  /// Body::curve_frame.
  const CurveBodyFrame& Frame(int body, const ElementState& state) const {
    return state.frames ? (*state.frames)[static_cast<size_t>(body)] : bodies_.at(body).curve_frame;
  }
  /// Runs the vehicle in a steady curve (a straight SteadyCurve{} restores straight track):
  /// every body's track frame from its reference position. @throws std::invalid_argument if
  /// the curve is not valid (SteadyCurve::IsValid).
  void SetSteadyCurve(const SteadyCurve& curve);
  /// Marks a body as a wheelset whose pitch is the axle's spin (Body::spinning_axle).
  /// @throws std::out_of_range for a bad index.
  void SetSpinningAxle(int body) { bodies_.at(body).spinning_axle = true; }
  const SteadyCurve& steady_curve() const { return curve_; }
  /// κ of the steady curve (1/m; 0 on straight track).
  double curvature_1_per_m() const { return curve_.curvature_1_per_m; }
  /// Small rotation (roll, pitch, yaw) of a body: θ = Jq · q + Ju · u.
  PointKinematics AngularKinematics(int body) const;
  /// Constant mass matrix (rigid body masses and inertias, modal masses; zero for internal nodes).
  /// A body's rotational DOFs carry the entries of its full inertia tensor between two active
  /// rotations; entries involving an inactive rotation are dropped (a blocked or prescribed
  /// rotation is a constraint, whose inertia loads go to the constraint).
  Eigen::MatrixXd MassMatrix() const;
  /// Generalised forces of all elements, gravity and the bodies' modal elastic and damping
  /// forces.
  Eigen::VectorXd Forces(const ElementState& state) const;
  /// Elastic and damping forces of the modal coordinates: f_k = −k11 e_k − c11 ė_k.
  void AddModalForces(const ElementState& state, Eigen::VectorXd* f) const;

 private:
  int AddDof(Dof dof);
  std::vector<Dof> dofs_;
  std::vector<Body> bodies_;
  std::vector<TrackInput> inputs_;
  std::vector<std::shared_ptr<const ForceElement>> elements_;
  double gravity_mps2_ = 0.0;
  SteadyCurve curve_;
};

}  // namespace railfreq::model
