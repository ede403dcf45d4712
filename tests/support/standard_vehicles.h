#pragma once
/// The standard vehicles of the test suite, built from the decks shipped in inputs/, for the
/// tests of the lower layers (linearize, analysis, timesim): they get a model::Vehicle or a
/// linearize::LinearSystem without including a tsc/, general_vehicle/, studies/ or app/
/// header. Paths are relative to inputs/ of the source tree. Each @throws what the deck
/// reader and the model builder throw (deck::DeckError, std::invalid_argument).
#include <array>
#include <string>
#include <vector>

#include "railfreq/linearize/linear_system.h"
#include "railfreq/model/vehicle.h"

namespace railfreq::testing {

/// The FULL car (TSC report §4) of a FULL deck, at the deck's first damping ratio β.
struct FullCar {
  model::Vehicle vehicle;            ///< tsc::BuildFullModel(deck, β)
  linearize::LinearSystem system;    ///< the FULL program's system of that β (tsc::RunFull)
  double speed_mps = 0.0;            ///< the deck's V
  double damping_ratio = 0.0;        ///< β
  int car_z = -1;                    ///< DOF index of the car body bounce
  std::string psd_spec;              ///< the deck's PSD card ("" without one)
};

/// Default: the 1970s intercity coach, inputs/full/intercity_1970s.deck.
FullCar LoadFullCar(const std::string& deck = "full/intercity_1970s.deck");

/// The LATERAL sample vehicle (TSC report §6) of a LATERAL deck: the program's system.
struct LateralSample {
  linearize::LinearSystem system;    ///< tsc::RunLateral's linear system
  double speed_mps = 0.0;            ///< the deck's V
  int iopt = 0;                      ///< the deck's IOPT (1 alignment, 2 cross-level input)
  std::array<int, 15> dof{};         ///< DOF index of each report coordinate (0-based)
  std::array<int, 4> wheelset_input{};   ///< the IOPT input of each wheelset, leading first
};

/// Default: the report's sample vehicle under alignment input, inputs/lateral/tsc_sample_iopt1.deck.
LateralSample LoadLateralSample(const std::string& deck = "lateral/tsc_sample_iopt1.deck");

/// A general vehicle deck (inputs/stability/…) built as the linear analyses build it
/// (quasi-linear contact).
struct GeneralVehicleModel {
  model::Vehicle vehicle;
  std::vector<int> blocked_dofs;     ///< the BLOCK cards' DOFs
  std::vector<int> wheelset_dofs;    ///< every DOF of every wheelset
};

GeneralVehicleModel LoadGeneralVehicle(const std::string& deck);

/// Manchester benchmark vehicle 1, inputs/stability/manchester_vehicle1.deck.
GeneralVehicleModel ManchesterVehicle1();

/// A FULL car with fixed parameters (V = 30 m/s, β = 0.2; not a shipped deck).
model::Vehicle FullTestVehicle();

/// A FLEX car (flexible car body, hanging mass; TSC report §5) with fixed parameters.
model::Vehicle FlexTestVehicle();

}  // namespace railfreq::testing
