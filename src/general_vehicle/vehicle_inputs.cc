#include "railfreq/general_vehicle/vehicle_inputs.h"

namespace railfreq::general_vehicle {

const char* ToString(VehicleBodyRole role) {
  switch (role) {
    case VehicleBodyRole::kCarBody: return "car body";
    case VehicleBodyRole::kBogie: return "bogie";
    case VehicleBodyRole::kWheelset: return "wheelset";
    case VehicleBodyRole::kOther: return "other";
  }
  return "other";
}

}  // namespace railfreq::general_vehicle
