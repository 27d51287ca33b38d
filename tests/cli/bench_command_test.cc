#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cli/cli_runner.h"
#include "support/external_data.h"

namespace tauwalk::test_support {
namespace {

namespace fs = std::filesystem;

using BenchCommandTest = CliTest;

std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// Whether `svg` is one well-formed element tree: every tag closed in order, attributes quoted,
// text free of stray '<' and '&' (only entities), an <svg> at the root.
::testing::AssertionResult WellFormed(const std::string& svg) {
  std::vector<std::string> open;
  std::size_t i = 0, roots = 0;
  while (i < svg.size()) {
    if (svg[i] == '&') {
      const std::size_t semi = svg.find(';', i);
      const std::string entity = svg.substr(i, semi == std::string::npos ? 1 : semi - i + 1);
      if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;" &&
          entity != "&#39;") {
        return ::testing::AssertionFailure() << "stray & at " << i;
      }
      i = semi + 1;
      continue;
    }
    if (svg[i] != '<') {
      if (open.empty() && svg[i] != '\n') {
        return ::testing::AssertionFailure() << "text outside at " << i;
      }
      ++i;
      continue;
    }
    const bool closing = i + 1 < svg.size() && svg[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_end = svg.find_first_of(" />\n", j);
    if (name_end == std::string::npos) return ::testing::AssertionFailure() << "cut tag at " << i;
    const std::string name = svg.substr(j, name_end - j);
    // To the tag's end, outside quoted attribute values.
    bool quoted = false;
    for (j = name_end; j < svg.size() && (quoted || svg[j] != '>'); ++j) {
      if (svg[j] == '"') quoted = !quoted;
      if (!quoted && svg[j] == '<') return ::testing::AssertionFailure() << "'<' in a tag at " << j;
    }
    if (j == svg.size()) return ::testing::AssertionFailure() << "unclosed tag " << name;
    if (closing) {
      if (open.empty() || open.back() != name) {
        return ::testing::AssertionFailure()
               << "</" << name << "> closes " << (open.empty() ? "nothing" : open.back());
      }
      open.pop_back();
    } else if (svg[j - 1] != '/') {
      if (open.empty() && (name != "svg" || ++roots > 1)) {
        return ::testing::AssertionFailure() << "root element " << name;
      }
      open.push_back(name);
    }
    i = j + 1;
  }
  if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> not closed";
  if (roots != 1) return ::testing::AssertionFailure() << "no <svg> root";
  return ::testing::AssertionSuccess();
}

// A tiny sweep: the reference crowd of 40 on the default square, 20 and 40 of them at its
// density, with and without boxes, among 0 and 6 boxes, on squares of 60 m and 40 m.
const std::vector<std::string> kTinySweep = {
    "--growth-crowd",       "40",    "--growth-actors", "20,40",
    "--growth-actor-boxes", "0,8",   "--growth-boxes",  "0,6",
    "--growth-sides",       "60,40", "--seconds",       "0.1"};

std::vector<std::string> Args(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

// A small grid, briefly: the table has a row per system and the ratio of their times.
TEST_F(BenchCommandTest, TimesTauwalkAndDetourCrowdOnTheSameScene) {
  const CliResult result =
      Tauwalk({"bench", "grid-200-20-10", "--runs", "2", "--seconds", "0.5", "--markdown"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_NE(result.out.find("median of 2 runs"), std::string::npos) << result.out;
  const std::vector<std::string> rows = LinesStartingWith(result.out, "| grid-200-20-10 |");
  ASSERT_EQ(rows.size(), 2u) << result.out;
  EXPECT_NE(rows[0].find("| tauwalk |"), std::string::npos);
  EXPECT_NE(rows[1].find("| DetourCrowd |"), std::string::npos);
  // Every actor of the scene is judged by both.
  EXPECT_NE(rows[0].find("/200 |"), std::string::npos) << rows[0];
  EXPECT_NE(rows[1].find("/200 |"), std::string::npos) << rows[1];
  EXPECT_EQ(LinesStartingWith(result.out, "- grid-200-20-10: DetourCrowd takes ").size(), 1u)
      << result.out;
}

TEST_F(BenchCommandTest, RunsTauwalkAloneWhenAsked) {
  const CliResult result =
      Tauwalk({"bench", "grid-100-0", "--runs", "1", "--seconds", "0.2", "--no-detour"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(LinesStartingWith(result.out, "grid-100-0").size(), 1u) << result.out;
  EXPECT_EQ(result.out.find("DetourCrowd takes"), std::string::npos);
}

TEST_F(BenchCommandTest, AMisspelledGridIsBadInputBeforeAnythingRuns) {
  for (const char* bad : {"grid-ten-5", "grid-100-0-w5", "grid-100-0-s1-w50"}) {
    const CliResult result = Tauwalk({"bench", "grid-100-0", bad});
    EXPECT_EQ(result.exit_code, 2) << bad;
    EXPECT_NE(result.err.find(std::string("error: ") + bad +
                              ": expected grid-<actors>-<boxes>[-<low obstacles>][-w<side m>]"
                              "[-s<seed>]"),
              std::string::npos)
        << result.err;
    EXPECT_EQ(result.out, "") << bad;
  }
}

TEST_F(BenchCommandTest, AGridOnASmallerSquareIsBenchedUnderItsName) {
  const CliResult result =
      Tauwalk({"bench", "grid-100-0-w40", "--runs", "1", "--seconds", "0.1", "--no-detour"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<std::string> rows = LinesStartingWith(result.out, "grid-100-0-w40 ");
  ASSERT_EQ(rows.size(), 1u) << result.out;
  EXPECT_NE(rows[0].find(" 0/100 "), std::string::npos) << rows[0];
}

// Each point of the sweep is a row of the table, and a point of its line in the plot.
TEST_F(BenchCommandTest, GrowthPlotsEverySweepForBothSystems) {
  const CliResult result =
      Tauwalk(Args({"bench", "--growth", "growth.svg", "--markdown"}, kTinySweep));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_NE(result.out.find("median of 1 run,"), std::string::npos) << result.out;
  // The actors sweep keeps the density of 40 on 200 m: 20 of them on 141 m, with 8 boxes per
  // 200 m square scaled to it.
  for (const char* scene : {"grid-20-0-w141", "grid-20-4-w141", "grid-40-8", "grid-40-6",
                            "grid-40-0-w60", "grid-40-0-w40"}) {
    EXPECT_EQ(LinesStartingWith(result.out, std::string("| ") + scene + " | tauwalk |").size(), 1u)
        << scene << "\n"
        << result.out;
    EXPECT_EQ(LinesStartingWith(result.out, std::string("| ") + scene + " | DetourCrowd |").size(),
              1u)
        << scene;
  }
  // grid-40-0 is a point of two sweeps (actors, boxes), and is run for each.
  EXPECT_EQ(LinesStartingWith(result.out, "| grid-40-0 | tauwalk |").size(), 2u);
  EXPECT_NE(result.out.find("wrote growth.svg"), std::string::npos);

  const std::string svg = ReadFile(work() / "growth.svg");
  EXPECT_TRUE(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_TRUE(WellFormed(svg));
  EXPECT_EQ(Count(svg, "<g class=\"panel\">"), 3u);
  // Lines: per system, two in the actors panel (without and with boxes), one in each other.
  EXPECT_EQ(Count(svg, "<path class=\"series\" style"), 6u);
  EXPECT_EQ(Count(svg, "<path class=\"series dashed\" style"), 2u);
  for (const char* line : {"tauwalk, no boxes", "tauwalk, 1 box per 5000 m²",
                           "DetourCrowd, no boxes", "DetourCrowd, 1 box per 5000 m²"}) {
    EXPECT_EQ(Count(svg, std::string("<title>") + line + "</title></path>"), 1u) << line;
  }
  EXPECT_EQ(Count(svg, "<title>tauwalk</title></path>"), 2u);
  EXPECT_EQ(Count(svg, "<title>DetourCrowd</title></path>"), 2u);
  // A point per scene and system: 4 + 2 + 2 scenes.
  EXPECT_EQ(Count(svg, "<circle class=\"point\""), 16u);
  EXPECT_EQ(Count(svg, ", grid-40-0-w40: "), 2u);  // Its tooltips name the scene.
  EXPECT_NE(svg.find("µs per actor-step"), std::string::npos);
  // Nothing left beside it.
  EXPECT_EQ(Entries(work()), (std::set<std::string>{"growth.svg"}));
}

TEST_F(BenchCommandTest, GrowthWithoutDetourCrowdPlotsTauwalkAlone) {
  const CliResult result =
      Tauwalk(Args({"bench", "--growth", "tauwalk.svg", "--no-detour"}, kTinySweep));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(Count(result.out, "DetourCrowd"), 1u) << result.out;  // The heading's "on 1".
  const std::string svg = ReadFile(work() / "tauwalk.svg");
  EXPECT_TRUE(WellFormed(svg));
  EXPECT_EQ(Count(svg, "<path class=\"series\" style") +
                Count(svg, "<path class=\"series dashed\" style"),
            4u);
  EXPECT_EQ(Count(svg, "<title>DetourCrowd"), 0u);
  EXPECT_EQ(Count(svg, "<circle class=\"point\""), 8u);
}

// Found before anything runs: nothing is printed on stdout and nothing is written.
TEST_F(BenchCommandTest, AGrowthPlotThatCannotBeWrittenIsBadInput) {
  fs::create_directory(work() / "plots");
  const std::vector<std::vector<std::string>> bad = {
      {"--growth", "missing/growth.svg"},
      {"--growth", "plots"},
      {"--growth", "plots/"},
      {"--growth", "growth.svg", "grid-100-0"},
      {"--growth", "growth.svg", "--growth-sides", "5"},
      {"--growth", "growth.svg", "--growth-actors", "10,x"},
      {"--growth-actors", "10,20"},
  };
  for (const std::vector<std::string>& args : bad) {
    const CliResult result = Tauwalk(Args({"bench"}, args));
    EXPECT_EQ(result.exit_code, 2) << args[1];
    EXPECT_NE(result.err.find("error: "), std::string::npos) << args[1];
    EXPECT_EQ(result.out, "") << args[1] << ": " << result.out;
  }
  const CliResult missing = Tauwalk({"bench", "--growth", "missing/growth.svg"});
  EXPECT_NE(missing.err.find("error: missing/growth.svg: cannot write missing/.growth.svg.tmp-"),
            std::string::npos)
      << missing.err;
  EXPECT_NE(Tauwalk({"bench", "--growth", "plots"}).err.find("error: plots: is a folder"),
            std::string::npos);
  EXPECT_EQ(Entries(work()), (std::set<std::string>{"plots"}));
  EXPECT_TRUE(fs::is_empty(work() / "plots"));
}

// SteerSuite's large cases, read from the suite's folder, in rows named by case.
TEST_F(BenchCommandTest, ASteerSuiteFolderThatIsNotThereIsBadInput) {
  const CliResult missing = Tauwalk({"bench", "--steersuite", "no-such-folder"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.out, "");
  EXPECT_NE(missing.err.find("no-such-folder"), std::string::npos) << missing.err;
}

TEST_F(BenchCommandTest, SteerSuiteLargeCasesAreBenchedByName) {
  const std::string suite = test_support::SteerSuiteDir().string();
  if (!std::filesystem::exists(suite)) GTEST_SKIP() << test_support::NoSteerSuiteCases();
  const CliResult result =
      Tauwalk({"bench", "--steersuite", suite, "--runs", "1", "--seconds", "0.1", "--no-detour"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"hallway-one-way", "hallway-two-way", "bottleneck-evacuation-2",
                           "bottleneck-squeeze", "office-complex", "4-way-oncomming"}) {
    EXPECT_EQ(LinesStartingWith(result.out, std::string(name) + " ").size(), 1u) << name << "\n"
                                                                                 << result.out;
  }
  EXPECT_EQ(LinesStartingWith(result.out, "grid-").size(), 0u);  // Not the default grids too.
}

TEST_F(BenchCommandTest, ASceneFileIsBenchedToo) {
  ASSERT_EQ(Tauwalk({"scene", "street"}).exit_code, 0);
  WriteFile(work() / "street.json", Tauwalk({"scene", "street"}).out);
  const CliResult result = Tauwalk({"bench", "street.json", "--runs", "1", "--seconds", "0.2"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(LinesStartingWith(result.out, "street.json            tauwalk ").size(), 1u)
      << result.out;
  EXPECT_EQ(LinesStartingWith(result.out, "street.json            DetourCrowd ").size(), 1u);
  EXPECT_EQ(LinesStartingWith(result.out, "street.json: DetourCrowd takes ").size(), 1u);
}

}  // namespace
}  // namespace tauwalk::test_support
