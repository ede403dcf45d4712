#pragma once
/// The embedded default deck of railfreq-stability: inputs/stability/manchester_vehicle1.deck
/// with its two profile files (inputs/lateral/profiles/MBench_S1002_v3.prw and
/// MBench_UIC60_v3.prr), compiled in at configure time, so the program runs with no
/// arguments and no source tree. The texts are written to a private temporary directory
/// (mirroring the repository's inputs/ layout), read, and the directory removed.
#include <string>

#include "railfreq/general_vehicle/vehicle_inputs.h"

namespace railfreq::app {

extern const char* const kStabilityDefaultDeckName;   ///< "manchester_vehicle1"

/// The embedded deck's text (for tests: it must equal the shipped file).
std::string StabilityDefaultDeckText();

/// @throws deck::DeckError (messages name "manchester_vehicle1.deck (embedded)");
///         std::runtime_error if the temporary directory cannot be written.
general_vehicle::VehicleInputs ReadStabilityDefaultDeck();

}  // namespace railfreq::app
