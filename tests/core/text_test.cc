#include "railfreq/core/text.h"

#include <gtest/gtest.h>

namespace railfreq::core {
namespace {

TEST(TextTest, UpperAndLowerMapAsciiLettersOnly) {
  EXPECT_EQ(Upper("Bogie1.ws2.yaw_9"), "BOGIE1.WS2.YAW_9");
  EXPECT_EQ(Lower("SPRING KY=2.0E6"), "spring ky=2.0e6");
  EXPECT_EQ(Upper("\xc3\xa9t\xc3\xa9"), "\xc3\xa9T\xc3\xa9");   // UTF-8 é bytes unchanged
  EXPECT_EQ(Lower(""), "");
}

TEST(TextTest, TrimRemovesLeadingAndTrailingWhiteSpaceOnly) {
  EXPECT_EQ(Trim(" \t\r\n 1:2:3 \f\v\n"), "1:2:3");
  EXPECT_EQ(Trim("a  b"), "a  b");
  EXPECT_EQ(Trim("   "), "");
  EXPECT_EQ(Trim(""), "");
}

}  // namespace
}  // namespace railfreq::core
