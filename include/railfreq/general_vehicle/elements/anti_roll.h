#pragma once
/// ANTIROLL name A= B= K= [C=]: relative roll stiffness and damping between two bodies
/// (model::RotationalSpringDamper about x), N·m/rad and N·m·s/rad. No point, no MIRROR.
#include "railfreq/general_vehicle/element_input.h"

namespace railfreq::general_vehicle {

struct AntiRollParameters : ElementParameters {
  double roll_stiffness_nm_per_rad = 0.0;
  double roll_damping_nms_per_rad = 0.0;

  std::shared_ptr<const ElementParameters> Mirrored() const override;
  void Build(const VehicleElementInput& element, const ElementBuildContext& context) const override;
  std::string Describe() const override;
};

}  // namespace railfreq::general_vehicle
