#include "tauwalk/core/fixed_text.h"

#include <gtest/gtest.h>

#include <string>

namespace tauwalk {
namespace {

TEST(FixedTextTest, HoldsWhatIsWrittenAndAppended) {
  FixedText<32> text("0.13 L");
  text.Append(" < ").Append("0.40 L");
  EXPECT_EQ(text.view(), "0.13 L < 0.40 L");
  EXPECT_EQ(text.str(), std::string("0.13 L < 0.40 L"));
  EXPECT_EQ(text.size(), 15u);
  text = "again";
  EXPECT_EQ(text.view(), "again");
  EXPECT_EQ(text, FixedText<32>("again"));
  EXPECT_FALSE(text.empty());
  EXPECT_TRUE(FixedText<8>().empty());
}

TEST(FixedTextTest, LeavesOffWhatDoesNotFit) {
  FixedText<8> text("steps deep");
  EXPECT_EQ(text.view(), "steps de");
  text.Append("more");
  EXPECT_EQ(text.view(), "steps de");
}

}  // namespace
}  // namespace tauwalk
