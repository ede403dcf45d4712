#pragma once
// Texts embedded at configure time (see src/app/stability_default_deck_data.cc.in).
namespace railfreq::app::internal {
extern const char* const kStabilityDeckText;          // inputs/stability/manchester_vehicle1.deck
extern const char* const kStabilityVehicleText;       // inputs/stability/manchester_vehicle1.inc
extern const char* const kStabilityWheelProfileText;  // inputs/lateral/profiles/MBench_S1002_v3.prw
extern const char* const kStabilityRailProfileText;   // inputs/lateral/profiles/MBench_UIC60_v3.prr
}  // namespace railfreq::app::internal
