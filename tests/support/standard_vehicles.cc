#include "support/standard_vehicles.h"

#include <utility>

#include "railfreq/general_vehicle/general_vehicle.h"
#include "railfreq/general_vehicle/vehicle_deck.h"
#include "railfreq/tsc/flex/flex_program.h"
#include "railfreq/tsc/full/full_deck.h"
#include "railfreq/tsc/full/full_program.h"
#include "railfreq/tsc/lateral/lateral_deck.h"
#include "railfreq/tsc/lateral/lateral_program.h"

namespace railfreq::testing {
namespace {

std::string Input(const std::string& deck) { return std::string(RAILFREQ_SOURCE_DIR) + "/inputs/" + deck; }

}  // namespace

FullCar LoadFullCar(const std::string& deck) {
  const tsc::FullInputs in = tsc::ReadFullDeck(Input(deck));
  tsc::FullRun run = tsc::RunFull(in);
  tsc::FullCase& fc = run.cases.at(0);
  tsc::FullModel fm = tsc::BuildFullModel(in, fc.beta);
  FullCar car;
  car.vehicle = std::move(fm.vehicle);
  car.system = std::move(fc.system);
  car.speed_mps = in.speed_mps;
  car.damping_ratio = fc.beta;
  car.car_z = fm.car_z;
  car.psd_spec = in.psd_spec;
  return car;
}

LateralSample LoadLateralSample(const std::string& deck) {
  const tsc::LateralInputs in = tsc::ReadLateralDeck(Input(deck));
  tsc::LateralRun run = tsc::RunLateral(in);
  LateralSample sample;
  sample.system = std::move(run.system);
  sample.speed_mps = in.speed_mps;
  sample.iopt = in.iopt;
  sample.dof = run.model.dof;
  sample.wheelset_input = run.model.wheelset_input;
  return sample;
}

GeneralVehicleModel LoadGeneralVehicle(const std::string& deck) {
  general_vehicle::GeneralVehicle gv =
      general_vehicle::BuildGeneralVehicle(general_vehicle::ReadVehicleDeck(Input(deck)));
  GeneralVehicleModel m;
  m.vehicle = std::move(gv.vehicle);
  m.blocked_dofs = gv.blocked_dofs;
  m.wheelset_dofs = gv.wheelset_dofs;
  return m;
}

GeneralVehicleModel ManchesterVehicle1() { return LoadGeneralVehicle("stability/manchester_vehicle1.deck"); }

model::Vehicle FullTestVehicle() {
  tsc::FullInputs full;
  full.speed_mps = 30.0;
  full.truck_wheelbase_m = 2.59;
  full.vehicle_wheelbase_m = 18.1;
  full.truck_mass_kg = 3200.0;
  full.body_mass_kg = 37000.0;
  full.primary_stiffness_n_per_m = 6.3e6;
  full.secondary_stiffness_n_per_m = 7.4e5;
  full.body_radius_of_gyration_m = 7.5;
  return tsc::BuildFullModel(full, 0.2).vehicle;
}

model::Vehicle FlexTestVehicle() {
  tsc::FlexInputs in;
  in.body_length_m = 25.9;
  in.body_cg_position_m = 12.0;
  in.truck_inset_m = 3.35;
  in.half_wheelbase_m = (25.9 - 2 * 3.35) / 2;
  in.truck_wheelbase_m = 2.59;
  in.hanging_mass_position_m = 9.0;
  in.truck_mass_kg = 5000.0;
  in.body_mass_kg = 38000.0;
  in.hanging_mass_kg = 4500.0;
  in.primary_stiffness_n_per_m = 5.0e6;
  in.secondary_stiffness_n_per_m = 8.0e5;
  in.secondary_damping_ratio = 0.15;
  in.hanging_stiffness_n_per_m = 1.2e7;
  in.hanging_damping_ratio = 0.1;
  in.speed_mps = 40.0;
  in.gravity_mps2 = 9.80665;
  in.incode = 1;
  in.bending_frequency_hz = 9.0;
  in.frequencies_hz = {1.0};
  return tsc::BuildFlexModel(in).vehicle;
}

}  // namespace railfreq::testing
