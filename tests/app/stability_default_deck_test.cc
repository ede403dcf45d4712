// The deck compiled into railfreq-stability must stay the one shipped in inputs/.
#include "app/stability_default_deck.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "railfreq/general_vehicle/vehicle_deck.h"

namespace railfreq::app {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(StabilityDefaultDeckTest, EmbeddedTextIsTheShippedDeck) {
  EXPECT_EQ(StabilityDefaultDeckText(),
            Slurp(std::string(RAILFREQ_SOURCE_DIR) + "/inputs/stability/manchester_vehicle1.deck"));
}

TEST(StabilityDefaultDeckTest, EmbeddedDeckReadsLikeTheShippedDeck) {
  const general_vehicle::VehicleInputs embedded = ReadStabilityDefaultDeck();
  const general_vehicle::VehicleInputs shipped = general_vehicle::ReadVehicleDeck(std::string(RAILFREQ_SOURCE_DIR) +
                                                "/inputs/stability/manchester_vehicle1.deck");
  EXPECT_EQ(embedded.title, shipped.title);
  ASSERT_EQ(embedded.bodies.size(), shipped.bodies.size());
  ASSERT_EQ(embedded.elements.size(), shipped.elements.size());
  ASSERT_EQ(embedded.contacts.size(), 1u);
  const auto& a = embedded.contacts[0].profile->setup;
  const auto& b = shipped.contacts[0].profile->setup;
  EXPECT_EQ(a.wheel_right.y_min(), b.wheel_right.y_min());
  EXPECT_EQ(a.rail_right.y_max(), b.rail_right.y_max());
  EXPECT_NE(embedded.deck_file.find("(embedded)"), std::string::npos);
}

}  // namespace
}  // namespace railfreq::app
