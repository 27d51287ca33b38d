#include "tauwalk/core/result.h"

#include <gtest/gtest.h>

#include <string>

namespace tauwalk {
namespace {

TEST(ResultTest, HoldsAValueOrEveryError) {
  const Result<int> ok = 3;
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok.value(), 3);
  const Result<int> bad =
      std::vector<Error>{{ErrorCode::kSchema, "a.json", "/x", "expected a number"},
                         {ErrorCode::kInvalidValue, "a.json", "/y", "too big"}};
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.errors().size(), 2u);
}

TEST(ResultTest, ErrorNamesFilePathAndWhatWasExpected) {
  const Error e{ErrorCode::kInvalidValue, "street.json", "/obstacles/3/height",
                "expected a number > 0, got -0.2"};
  EXPECT_EQ(e.ToString(), "street.json: /obstacles/3/height: expected a number > 0, got -0.2");
  const Error no_path{ErrorCode::kIo, "x.json", "", "cannot open"};
  EXPECT_EQ(no_path.ToString(), "x.json: cannot open");
}

TEST(StatusTest, OkWhenEmpty) {
  EXPECT_TRUE(Status().ok());
  EXPECT_FALSE(Status(Error{}).ok());
}

void ThrowingHandler(const char*, const char*, int) { throw std::string("assert"); }

TEST(AssertTest, AnInstalledHandlerIsCalled) {
  const AssertHandler previous = SetAssertHandler(&ThrowingHandler);
  EXPECT_THROW(TAUWALK_ASSERT(1 + 1 == 3), std::string);
  SetAssertHandler(previous);
}

}  // namespace
}  // namespace tauwalk
