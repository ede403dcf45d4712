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

TEST(TextTest, ValidUtf8ReplacesEachIllFormedByte) {
  EXPECT_EQ(ValidUtf8("plain ASCII"), "plain ASCII");
  EXPECT_EQ(ValidUtf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\x86"), "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x9A\x86");
  const std::string r = "\xEF\xBF\xBD";
  EXPECT_EQ(ValidUtf8("A\xFF" "B"), "A" + r + "B");          // not a lead byte
  EXPECT_EQ(ValidUtf8("\xC3"), r);                          // truncated
  EXPECT_EQ(ValidUtf8("\xC0\xAF"), r + r);                  // overlong '/'
  EXPECT_EQ(ValidUtf8("\xED\xA0\x80"), r + r + r);          // surrogate U+D800
  EXPECT_EQ(ValidUtf8("\xF4\x90\x80\x80"), r + r + r + r);  // above U+10FFFF
  EXPECT_TRUE(IsValidUtf8("caf\xC3\xA9"));
  EXPECT_FALSE(IsValidUtf8("caf\xE9"));   // Latin-1 e-acute
}

}  // namespace
}  // namespace railfreq::core
