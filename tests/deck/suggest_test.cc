#include "railfreq/deck/suggest.h"

#include <gtest/gtest.h>

namespace railfreq::deck {
namespace {

TEST(SuggestNameTest, NearestWithinTheEditLimit) {
  const std::vector<std::string_view> keys = {"MASS", "IXX", "IYY", "IZZ", "MIRROR"};
  EXPECT_EQ(SuggestName("MAS", keys), "MASS");       // one insertion
  EXPECT_EQ(SuggestName("MSAS", keys), "MASS");      // a swap of neighbours counts 1
  EXPECT_EQ(SuggestName("MIROR", keys), "MIRROR");
  EXPECT_EQ(SuggestName("IXY", keys), "IXX");        // the first of equally near ones
  EXPECT_EQ(SuggestName("QQQ", keys), "");           // none within 1 for 3 characters
  EXPECT_EQ(SuggestName("MASSES", keys), "MASS");    // 2 for longer names
  EXPECT_EQ(SuggestName("K", {"X"}), "");            // never the whole name replaced
  EXPECT_EQ(SuggestName("KX", {}), "");
}

}  // namespace
}  // namespace railfreq::deck
