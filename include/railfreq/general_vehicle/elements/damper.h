#pragma once
/// DAMPER name A= B= AXIS=x|y|z [X= Y= Z=] v1 F1 v2 F2 … [MIRROR=Y], or along the line
/// X= Y= Z= → XB= YB= ZB= instead of AXIS=: a force–velocity table (m/s, N; US in/s, lb),
/// ≥ 2 pairs, v strictly increasing, F non-decreasing, F(0) = 0 (model::TabulatedDamper).
/// The linear analyses use the slope at v = 0 from above (a note when it changes there).
#include <vector>

#include "railfreq/general_vehicle/element_input.h"

namespace railfreq::general_vehicle {

struct DamperParameters : ElementParameters {
  ElementLine line;
  std::vector<double> table_velocity_mps, table_force_n;

  std::shared_ptr<const ElementParameters> Mirrored() const override;
  void Build(const VehicleElementInput& element, const ElementBuildContext& context) const override;
  std::string Describe() const override;
};

}  // namespace railfreq::general_vehicle
