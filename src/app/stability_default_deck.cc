#include "app/stability_default_deck.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "app/internal/stability_default_deck_data.h"
#include "railfreq/general_vehicle/vehicle_deck.h"

namespace railfreq::app {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& path, const char* text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

const char* const kStabilityDefaultDeckName = "manchester_vehicle1";

std::string StabilityDefaultDeckText() { return internal::kStabilityDeckText; }

general_vehicle::VehicleInputs ReadStabilityDefaultDeck() {
  std::random_device rd;
  const fs::path root = fs::temp_directory_path() / fmt::format("railfreq-default-{:08x}", rd());
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } cleanup{root};
  Write(root / "stability/manchester_vehicle1.inc", internal::kStabilityVehicleText);
  Write(root / "lateral/profiles/MBench_S1002_v3.prw", internal::kStabilityWheelProfileText);
  Write(root / "lateral/profiles/MBench_UIC60_v3.prr", internal::kStabilityRailProfileText);
  return general_vehicle::ParseVehicleDeck(internal::kStabilityDeckText,
                          std::string(kStabilityDefaultDeckName) + ".deck (embedded)",
                          root / "stability");
}

}  // namespace railfreq::app
