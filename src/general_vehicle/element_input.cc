#include "railfreq/general_vehicle/element_input.h"

namespace railfreq::general_vehicle {

model::Attachment ElementBuildContext::At(const std::string& body, const Eigen::Vector3d& p_m) const {
  if (body == kGroundBody) return model::Attachment::Ground();
  const int i = body_index_->at(body);
  return model::Attachment::BodyPoint(i, p_m - vehicle_->bodies()[i].position_m);
}

int ElementBuildContext::BodyOrGround(const std::string& body) const {
  return body == kGroundBody ? -1 : body_index_->at(body);
}

}  // namespace railfreq::general_vehicle
