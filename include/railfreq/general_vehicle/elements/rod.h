#pragma once
/// ROD name A= B= K= [C=] [X= Y= Z=] [XB= YB= ZB=] [MIRROR=Y]: axial spring–damper
/// (model::AxialSpringDamper, N/m and N·s/m) from the A point X= Y= Z= to the B point
/// (default: the A point moved 1 m along x), e.g. a traction rod.
#include <Eigen/Core>

#include "railfreq/general_vehicle/element_input.h"

namespace railfreq::general_vehicle {

struct RodParameters : ElementParameters {
  Eigen::Vector3d point_b_m = Eigen::Vector3d::Zero();   ///< B end, vehicle frame
  double stiffness_n_per_m = 0.0;
  double damping_n_s_per_m = 0.0;

  std::shared_ptr<const ElementParameters> Mirrored() const override;
  void Build(const VehicleElementInput& element, const ElementBuildContext& context) const override;
  std::string Describe() const override;
};

}  // namespace railfreq::general_vehicle
