#pragma once
/// FRICTION name A= B= AXIS=x|y|z [X= Y= Z=] F0= [V0=0.001] [K=0] [MIRROR=Y], or along a
/// line as DAMPER: regularised dry friction F0 tanh(v/v0) (N, m/s; US lb, in/s) with a
/// parallel spring K (model::DryFriction). The linear analyses see the viscous c = F0/v0.
#include "railfreq/general_vehicle/element_input.h"

namespace railfreq::general_vehicle {

struct FrictionParameters : ElementParameters {
  ElementLine line;
  double friction_force_n = 0.0;              ///< F0
  double regularisation_velocity_mps = 0.0;   ///< v0
  double stiffness_n_per_m = 0.0;             ///< K, in parallel

  std::shared_ptr<const ElementParameters> Mirrored() const override;
  void Build(const VehicleElementInput& element, const ElementBuildContext& context) const override;
  std::string Describe() const override;
};

}  // namespace railfreq::general_vehicle
