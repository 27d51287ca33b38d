#include "progress_bar.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace tauwalk::cli {
namespace {

TEST(FormatProgressLine, FillsTheBarInProportion) {
  EXPECT_EQ(FormatProgressLine("simulating", 10, 40, "actors done", 8),
            "simulating [##------] 10/40 actors done");
  EXPECT_EQ(FormatProgressLine("animating", 0, 3, "actors posed", 6),
            "animating  [------] 0/3 actors posed");
  EXPECT_EQ(FormatProgressLine("writing", 1, 1, "", 4), "writing    [####] 1/1 ");
}

TEST(FormatProgressLine, ClampsWhatIsOutOfRange) {
  EXPECT_EQ(FormatProgressLine("x", 9, 4, "", 4), "x          [####] 4/4 ");
  EXPECT_EQ(FormatProgressLine("x", -2, 4, "", 4), "x          [----] 0/4 ");
  EXPECT_EQ(FormatProgressLine("x", 0, 0, "", 2), "x          [##] 0/0 ");
}

// Reads back what a bar wrote to a temporary file.
std::string Written(std::FILE* f) {
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text += static_cast<char>(c);
  return text;
}

TEST(ProgressBar, DrawsInPlaceWhenForcedAndClearsTheLine) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(ProgressMode::kAlways, f);
    EXPECT_TRUE(bar.enabled());
    bar.Update("simulating", 1, 2, "actors done");
    bar.Update("simulating", 2, 2, "actors done");  // The last state is always drawn.
  }
  const std::string text = Written(f);
  std::fclose(f);
  EXPECT_EQ(text.rfind("\rsimulating [", 0), 0u) << text;
  EXPECT_NE(text.find("2/2 actors done\x1b[K"), std::string::npos) << text;
  EXPECT_EQ(text.substr(text.size() - 4), "\r\x1b[K");  // Cleared on the way out.
}

TEST(ProgressBar, IsSilentWhenNotATerminalOrAskedToBe) {
  for (const ProgressMode mode : {ProgressMode::kAuto, ProgressMode::kNever}) {
    std::FILE* f = std::tmpfile();  // Not a terminal.
    ASSERT_NE(f, nullptr);
    {
      ProgressBar bar(mode, f);
      EXPECT_FALSE(bar.enabled());
      bar.Update("simulating", 2, 2, "actors done");
    }
    EXPECT_EQ(Written(f), "");
    std::fclose(f);
  }
}

}  // namespace
}  // namespace tauwalk::cli
