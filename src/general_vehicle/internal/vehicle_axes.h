#pragma once
/// Axis names of the general deck: x y z roll pitch yaw, any case.
#include <optional>
#include <string>

#include "railfreq/core/text.h"
#include "railfreq/model/dof.h"

namespace railfreq::general_vehicle::internal {

inline std::optional<model::Axis> ParseAxis(const std::string& text) {
  const std::string t = core::Lower(text);
  if (t == "x") return model::Axis::kX;
  if (t == "y") return model::Axis::kY;
  if (t == "z") return model::Axis::kZ;
  if (t == "roll") return model::Axis::kRoll;
  if (t == "pitch") return model::Axis::kPitch;
  if (t == "yaw") return model::Axis::kYaw;
  return std::nullopt;
}

}  // namespace railfreq::general_vehicle::internal
