// The deck compiled into railfreq-full must stay the one shipped in inputs/.
#include <gtest/gtest.h>

#include "app/default_decks.h"
#include "railfreq/tsc/full/full_deck.h"

namespace railfreq::app {
namespace {

TEST(FullDefaultDeckTest, EmbeddedDeckReadsLikeTheShippedDeck) {
  const tsc::FullInputs embedded = tsc::ParseFullDeck(kFullDefaultDeck, "<embedded>");
  const tsc::FullInputs shipped =
      tsc::ReadFullDeck(std::string(RAILFREQ_SOURCE_DIR) + "/inputs/full/intercity_1970s.deck");
  EXPECT_EQ(embedded.title, shipped.title);
  EXPECT_EQ(embedded.speed_mps, shipped.speed_mps);
  EXPECT_EQ(embedded.truck_wheelbase_m, shipped.truck_wheelbase_m);
  EXPECT_EQ(embedded.vehicle_wheelbase_m, shipped.vehicle_wheelbase_m);
  EXPECT_EQ(embedded.truck_mass_kg, shipped.truck_mass_kg);
  EXPECT_EQ(embedded.body_mass_kg, shipped.body_mass_kg);
  EXPECT_EQ(embedded.primary_stiffness_n_per_m, shipped.primary_stiffness_n_per_m);
  EXPECT_EQ(embedded.secondary_stiffness_n_per_m, shipped.secondary_stiffness_n_per_m);
  EXPECT_EQ(embedded.damping_ratios, shipped.damping_ratios);
  EXPECT_EQ(embedded.body_radius_of_gyration_m, shipped.body_radius_of_gyration_m);
  EXPECT_EQ(embedded.truck_pitch_inertia_kg_m2, shipped.truck_pitch_inertia_kg_m2);
  EXPECT_EQ(embedded.gravity_mps2, shipped.gravity_mps2);
  EXPECT_EQ(embedded.frequencies_hz, shipped.frequencies_hz);
  EXPECT_EQ(embedded.echo.values.size(), shipped.echo.values.size());
}

}  // namespace
}  // namespace railfreq::app
