#pragma once
/// BUMPSTOP name A= B= AXIS=x|y|z [X= Y= Z=] d1 F1 d2 F2 … [MIRROR=Y]: a symmetric force
/// table (m, N) with clearance d1 (F1 = 0) along one axis (model::Bumpstop); the linear
/// analyses use the tangent at the reference position, zero inside the clearance.
#include <vector>

#include "railfreq/general_vehicle/element_input.h"

namespace railfreq::general_vehicle {

struct BumpstopParameters : ElementParameters {
  model::Axis axis = model::Axis::kZ;
  std::vector<double> table_deflection_m, table_force_n;   ///< increasing; non-decreasing

  std::shared_ptr<const ElementParameters> Mirrored() const override;
  void Build(const VehicleElementInput& element, const ElementBuildContext& context) const override;
  std::string Describe() const override;
};

}  // namespace railfreq::general_vehicle
