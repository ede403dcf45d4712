#pragma once
/// SERIES name A= B= AXIS=x|y|z C= K= [X= Y= Z=] [MIRROR=Y]: a damper c (N·s/m) in series
/// with a stiffness k (N/m) along one axis (model::AddSeriesSpringDamper: a massless node,
/// one first-order state).
#include "railfreq/general_vehicle/element_input.h"

namespace railfreq::general_vehicle {

struct SeriesParameters : ElementParameters {
  model::Axis axis = model::Axis::kZ;
  double damping_n_s_per_m = 0.0;     ///< C
  double stiffness_n_per_m = 0.0;     ///< K, the series stiffness

  std::shared_ptr<const ElementParameters> Mirrored() const override;
  void Build(const VehicleElementInput& element, const ElementBuildContext& context) const override;
  std::string Describe() const override;
};

}  // namespace railfreq::general_vehicle
