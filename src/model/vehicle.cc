#include "railfreq/model/vehicle.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <fmt/format.h>

namespace railfreq::model {

const char* AxisName(Axis axis) {
  switch (axis) {
    case Axis::kX: return "x";
    case Axis::kY: return "y";
    case Axis::kZ: return "z";
    case Axis::kRoll: return "roll";
    case Axis::kPitch: return "pitch";
    case Axis::kYaw: return "yaw";
  }
  return "?";
}

ForceJacobians ForceJacobians::Zero(int num_dofs, int num_inputs) {
  return {Eigen::MatrixXd::Zero(num_dofs, num_dofs), Eigen::MatrixXd::Zero(num_dofs, num_dofs),
          Eigen::MatrixXd::Zero(num_dofs, num_inputs), Eigen::MatrixXd::Zero(num_dofs, num_inputs)};
}

int Vehicle::AddDof(Dof dof) {
  for (const Dof& d : dofs_) {
    if (d.name == dof.name) throw std::invalid_argument("duplicate DOF name '" + dof.name + "'");
  }
  dofs_.push_back(std::move(dof));
  return num_dofs() - 1;
}

int Vehicle::AddRigidBody(const std::string& name, double mass_kg,
                          const Eigen::Vector3d& inertia_kg_m2, const Eigen::Vector3d& position_m,
                          const std::vector<Axis>& dofs) {
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) {
    throw std::invalid_argument(fmt::format("body '{}': mass must be > 0, got {}", name, mass_kg));
  }
  for (int i = 0; i < 3; ++i) {
    if (!(inertia_kg_m2[i] >= 0.0) || !std::isfinite(inertia_kg_m2[i])) {
      throw std::invalid_argument(fmt::format("body '{}': inertia must be >= 0", name));
    }
  }
  Body body;
  body.name = name;
  body.mass_kg = mass_kg;
  body.inertia_kg_m2 = inertia_kg_m2;
  body.position_m = position_m;
  body.curve_frame = CurveFrameOf(curve_.curvature_1_per_m, position_m);
  body.curve_frame.track_roll_rad = curve_.TrackRollRad();
  const int index = static_cast<int>(bodies_.size());
  for (Axis axis : dofs) {
    const int a = static_cast<int>(axis);
    if (body.dof_index[a] >= 0) {
      throw std::invalid_argument(fmt::format("body '{}': axis {} given twice", name, AxisName(axis)));
    }
    if (a >= 3 && !(inertia_kg_m2[a - 3] > 0.0)) {
      throw std::invalid_argument(
          fmt::format("body '{}': active rotation {} needs an inertia > 0", name, AxisName(axis)));
    }
    body.dof_index[a] = AddDof({name + "." + AxisName(axis), DofKind::kRigid, index, axis, -1});
  }
  bodies_.push_back(std::move(body));
  return index;
}

void Vehicle::SetInertiaProducts(int body_index, const Eigen::Vector3d& ixy_ixz_iyz) {
  Body& b = bodies_.at(body_index);
  if (!ixy_ixz_iyz.allFinite()) {
    throw std::invalid_argument(
        fmt::format("body '{}': inertia products must be finite", b.name));
  }
  Body candidate = b;
  candidate.inertia_products_kg_m2 = ixy_ixz_iyz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(candidate.InertiaTensor(),
                                                           Eigen::EigenvaluesOnly);
  const Eigen::Vector3d& lambda = eig.eigenvalues();   // ascending
  const double scale = lambda.cwiseAbs().maxCoeff();
  if (eig.info() != Eigen::Success || lambda[0] < -1e-12 * scale) {
    throw std::invalid_argument(fmt::format(
        "body '{}': inertia tensor with products ({}, {}, {}) is not positive semi-definite "
        "(smallest eigenvalue {})",
        b.name, ixy_ixz_iyz[0], ixy_ixz_iyz[1], ixy_ixz_iyz[2], lambda[0]));
  }
  b.inertia_products_kg_m2 = ixy_ixz_iyz;
}

int Vehicle::AddMode(int body_index, BodyMode mode) {
  Body& body = bodies_.at(body_index);
  if (!(mode.generalized_mass > 0.0) || !(mode.generalized_stiffness >= 0.0) ||
      !(mode.generalized_damping >= 0.0) || !mode.vertical_shape) {
    throw std::invalid_argument(fmt::format(
        "body '{}' mode '{}': needs generalised mass > 0, stiffness and damping >= 0 and a shape",
        body.name, mode.name));
  }
  const int mode_index = static_cast<int>(body.modes.size());
  const int dof = AddDof({body.name + "." + mode.name, DofKind::kModal, body_index, Axis::kZ,
                          mode_index});
  body.modes.push_back(std::move(mode));
  body.mode_dof_index.push_back(dof);
  return dof;
}

int Vehicle::AddInternalNode(const std::string& name, Axis axis) {
  return AddDof({name, DofKind::kInternalNode, -1, axis, -1});
}

int Vehicle::AddTrackInput(const std::string& name, double x_m, Axis direction) {
  if (direction != Axis::kZ && direction != Axis::kY && direction != Axis::kRoll) {
    throw std::invalid_argument("track input '" + name + "': direction must be z, y or roll");
  }
  inputs_.push_back({name, x_m, direction});
  return num_inputs() - 1;
}

void Vehicle::PrescribeAxis(int body_index, Axis axis, int input, double gain) {
  Body& b = bodies_.at(body_index);
  const int a = static_cast<int>(axis);
  if (b.dof_index[a] >= 0) {
    throw std::invalid_argument(fmt::format("body '{}': axis {} is a DOF, it cannot be prescribed",
                                            b.name, AxisName(axis)));
  }
  if (input < 0 || input >= num_inputs()) {
    throw std::invalid_argument(fmt::format("body '{}': no track input {}", b.name, input));
  }
  b.prescribed_input[a] = input;
  b.prescribed_gain[a] = gain;
}

PointKinematics Vehicle::AngularKinematics(int body_index) const {
  PointKinematics k{Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, num_dofs()),
                    Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, num_inputs())};
  const Body& b = bodies_.at(body_index);
  for (int a = 0; a < 3; ++a) {
    if (b.dof_index[3 + a] >= 0) k.Jq(a, b.dof_index[3 + a]) = 1.0;
    if (b.prescribed_input[3 + a] >= 0) k.Ju(a, b.prescribed_input[3 + a]) += b.prescribed_gain[3 + a];
  }
  return k;
}

void Vehicle::AddElement(std::shared_ptr<const ForceElement> element) {
  if (!element) throw std::invalid_argument("null force element");
  elements_.push_back(std::move(element));
}

void Vehicle::ReplaceElement(std::size_t i, std::shared_ptr<const ForceElement> element) {
  if (!element) throw std::invalid_argument("null force element");
  elements_.at(i) = std::move(element);
}

int Vehicle::DofIndex(const std::string& name) const {
  for (int i = 0; i < num_dofs(); ++i) {
    if (dofs_[i].name == name) return i;
  }
  throw std::out_of_range("no DOF named '" + name + "'");
}

PointKinematics Vehicle::Kinematics(const Attachment& point) const {
  PointKinematics k{Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, num_dofs()),
                    Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, num_inputs())};
  switch (point.kind) {
    case Attachment::Kind::kGround:
      break;
    case Attachment::Kind::kTrackInput: {
      const TrackInput& in = inputs_.at(point.index);
      if (in.direction == Axis::kRoll) {
        throw std::invalid_argument("track input '" + in.name +
                                    "' is a cross-level (roll) input, not a point");
      }
      k.Ju(static_cast<int>(in.direction), point.index) = 1.0;
      break;
    }
    case Attachment::Kind::kInternalNode: {
      if (dofs_.at(point.index).kind != DofKind::kInternalNode) {
        throw std::invalid_argument("attachment refers to DOF '" + dofs_[point.index].name +
                                    "', which is not an internal node");
      }
      k.Jq(static_cast<int>(point.axis), point.index) = 1.0;
      break;
    }
    case Attachment::Kind::kBody: {
      const Body& b = bodies_.at(point.index);
      const Eigen::Vector3d& r = point.r_BoP_B;
      for (int a = 0; a < 3; ++a) {
        if (b.dof_index[a] >= 0) k.Jq(a, b.dof_index[a]) += 1.0;
      }
      // θ × r: columns of the skew matrix −[r]× for θ = e_roll, e_pitch, e_yaw.
      const Eigen::Vector3d ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
      const Eigen::Vector3d rot[3] = {ex.cross(r), ey.cross(r), ez.cross(r)};
      for (int a = 0; a < 3; ++a) {
        const int dof = b.dof_index[3 + a];
        if (dof >= 0) k.Jq.col(dof) += rot[a];
        const int in = b.prescribed_input[3 + a];
        if (in >= 0) k.Ju.col(in) += b.prescribed_gain[3 + a] * rot[a];
        const int tin = b.prescribed_input[a];
        if (tin >= 0) k.Ju(a, tin) += b.prescribed_gain[a];
      }
      for (size_t m = 0; m < b.modes.size(); ++m) {
        k.Jq(2, b.mode_dof_index[m]) += b.modes[m].vertical_shape(r.x());
      }
      break;
    }
  }
  return k;
}

Eigen::MatrixXd Vehicle::MassMatrix() const {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(num_dofs(), num_dofs());
  for (const Body& b : bodies_) {
    for (int a = 0; a < 3; ++a) {
      const int dof = b.dof_index[a];
      if (dof >= 0) m(dof, dof) = b.mass_kg;
    }
    // Inertia tensor on the active rotations (roll, pitch, yaw = tensor rows x, y, z).
    const Eigen::Matrix3d tensor = b.InertiaTensor();
    for (int i = 0; i < 3; ++i) {
      const int di = b.dof_index[3 + i];
      if (di < 0) continue;
      for (int j = 0; j < 3; ++j) {
        const int dj = b.dof_index[3 + j];
        if (dj >= 0) m(di, dj) = tensor(i, j);
      }
    }
    for (size_t k = 0; k < b.modes.size(); ++k) {
      m(b.mode_dof_index[k], b.mode_dof_index[k]) = b.modes[k].generalized_mass;
    }
  }
  return m;
}

void Vehicle::AddModalForces(const ElementState& state, Eigen::VectorXd* f) const {
  for (const Body& b : bodies_) {
    for (size_t k = 0; k < b.modes.size(); ++k) {
      const int dof = b.mode_dof_index[k];
      (*f)[dof] -= b.modes[k].generalized_stiffness * (dofs_[dof].static_value + state.q[dof]) +
                   b.modes[k].generalized_damping * state.qd[dof];
    }
  }
}

Eigen::VectorXd Vehicle::Forces(const ElementState& state) const {
  Eigen::VectorXd f = GravityForces(state.speed_mps, state.frames);
  AddFrameInertialForces(state, &f);
  for (const auto& element : elements_) element->AddForces(*this, state, &f);
  AddModalForces(state, &f);
  return f;
}

}  // namespace railfreq::model
