#include "railfreq/core/csv.h"

#include <gtest/gtest.h>

namespace railfreq::core {
namespace {

// RFC 4180 §2.6–2.7: fields with a comma, a double quote or a line break are enclosed in
// double quotes, and a double quote inside is written twice.
TEST(CoreCsvTest, QuotesOnlyWhereRfc4180Requires) {
  EXPECT_EQ(CsvField("car body lower sway"), "car body lower sway");
  EXPECT_EQ(CsvField(""), "");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("12\" wheel"), "\"12\"\" wheel\"");
  EXPECT_EQ(CsvField("line\nbreak"), "\"line\nbreak\"");
  EXPECT_EQ(CsvField("cr\r"), "\"cr\r\"");
}

}  // namespace
}  // namespace railfreq::core
