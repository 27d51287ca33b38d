// `--animate LIST` read against a scene's actors, without running the command.
#include "actor_selection.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace tauwalk::cli {
namespace {

scene::SceneDesc SceneWithActors(const std::vector<std::string>& ids) {
  scene::SceneDesc scene;
  scene.name = "test";
  for (const std::string& id : ids) {
    scene::ActorDesc a;
    a.id = id;
    scene.actors.push_back(a);
  }
  return scene;
}

std::vector<bool> Selected(const std::string& list, const scene::SceneDesc& scene) {
  const Result<std::vector<bool>> r = ParseActorSelection(list, scene);
  EXPECT_TRUE(r.ok()) << list << ": " << (r.ok() ? "" : r.errors().front().ToString());
  return r.ok() ? r.value() : std::vector<bool>{};
}

TEST(ActorSelectionTest, AllAndNone) {
  const scene::SceneDesc s = SceneWithActors({"a", "b", "c"});
  EXPECT_EQ(Selected("all", s), std::vector<bool>(3, true));
  EXPECT_EQ(Selected(" none ", s), std::vector<bool>(3, false));
}

TEST(ActorSelectionTest, IndicesRangesAndIdsMayOverlap) {
  const scene::SceneDesc s = SceneWithActors({"a0", "walker", "a-2", "3x", "a4", "a5"});
  EXPECT_EQ(Selected("0,3-4", s), (std::vector<bool>{true, false, false, true, true, false}));
  EXPECT_EQ(Selected("walker, a-2 ,1-2,2", s),
            (std::vector<bool>{false, true, true, false, false, false}));
  EXPECT_EQ(Selected("5-5,3x", s), (std::vector<bool>{false, false, false, true, false, true}));
}

TEST(ActorSelectionTest, DigitsAreIndicesNeverIds) {
  // An actor whose id is "2" is actor 0: "2" still means the third actor.
  const scene::SceneDesc s = SceneWithActors({"2", "b", "c"});
  EXPECT_EQ(Selected("2", s), (std::vector<bool>{false, false, true}));
}

TEST(ActorSelectionTest, EveryBadEntryIsAnErrorNamingOptionAndEntry) {
  const scene::SceneDesc s = SceneWithActors({"a", "b", "c"});
  for (const std::string list : {"3", "0-3", "2-1", "x", "a,,b", "", "none,a", "a,all", "1-", "-1",
                                 "18446744073709551616"}) {
    const Result<std::vector<bool>> r = ParseActorSelection(list, s);
    ASSERT_FALSE(r.ok()) << list;
    ASSERT_EQ(r.errors().size(), 1u) << list;
    const std::string message = r.errors().front().ToString();
    EXPECT_EQ(message.rfind("--animate: ", 0), 0u) << message;
  }
  const Result<std::vector<bool>> two = ParseActorSelection("x,1,9", s);
  ASSERT_FALSE(two.ok());
  ASSERT_EQ(two.errors().size(), 2u);
  EXPECT_NE(two.errors()[0].message.find("'x'"), std::string::npos) << two.errors()[0].message;
  EXPECT_NE(two.errors()[0].message.find("a, b, c"), std::string::npos);
  EXPECT_NE(two.errors()[1].message.find("'9'"), std::string::npos) << two.errors()[1].message;
  EXPECT_NE(two.errors()[1].message.find("indices 0-2"), std::string::npos);
}

TEST(ActorSelectionTest, FormatsRunsAsRanges) {
  EXPECT_EQ(FormatActorSelection({}), "");
  EXPECT_EQ(FormatActorSelection({false, false}), "");
  EXPECT_EQ(FormatActorSelection({true, false, false, true, true, false, true, true, true}),
            "0,3,4,6-8");
  const scene::SceneDesc s = SceneWithActors(std::vector<std::string>(25, "a"));
  EXPECT_EQ(FormatActorSelection(Selected("0,3,10-19", s)), "0,3,10-19");
}

}  // namespace
}  // namespace tauwalk::cli
