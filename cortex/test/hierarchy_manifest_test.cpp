// Tests for cortex/src/hierarchy_manifest.cpp.

#include "petrel/cortex/hierarchy_manifest.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/cortex/diagnostic.h"

namespace petrel::cortex {
namespace {

using testing::ElementsAre;
using testing::HasSubstr;

TEST(HierarchyManifestTest, ReadsRootLevelDirectoriesAndFiles) {
  const HierarchyManifest dut = ParseHierarchyManifest(R"(
root: RoleAttacker
level: behavior_coordinator
nets: [roles, /abs/behaviours]
files:
  BehaviorStop: special/stop.xml
)",
                                                       "robot.yaml", "/robots/r1");
  EXPECT_EQ(dut.root, "RoleAttacker");
  EXPECT_EQ(dut.root_level, Level::kBehaviorCoordinator);
  EXPECT_THAT(dut.net_directories, ElementsAre("/robots/r1/roles", "/abs/behaviours"));
  EXPECT_EQ(dut.files.at("BehaviorStop"), "/robots/r1/special/stop.xml");
  EXPECT_EQ(dut.source, "robot.yaml");
}

TEST(HierarchyManifestTest, DefaultsToTheTeamOrganizerAndTheManifestDirectory) {
  const HierarchyManifest dut = ParseHierarchyManifest("root: TacticBase\n", "r.yaml", "/r");
  EXPECT_EQ(dut.root_level, Level::kTeamOrganizer);
  EXPECT_THAT(dut.net_directories, ElementsAre("/r/."));
}

TEST(HierarchyManifestTest, ReportsProblemsWithLines) {
  auto errors = [](const std::string& text) -> std::string {
    try {
      ParseHierarchyManifest(text, "r.yaml", "");
    } catch (const LoadError& e) {
      return e.what();
    }
    return "(loaded)";
  };
  EXPECT_THAT(
      errors("root: T\nlevle: team_organizer\n"),
      HasSubstr("r.yaml:2: error: unknown key 'levle' (expected root, level, nets or files)"));
  EXPECT_THAT(errors("root: T\nlevel: coach\n"), HasSubstr("r.yaml:2: error: unknown level"));
  EXPECT_THAT(errors("nets: [a]\n"), HasSubstr("r.yaml:1: error: no root net"));
  EXPECT_THAT(errors("root: [T\n"), HasSubstr("r.yaml:2: error: malformed YAML"));
  EXPECT_THAT(errors("- a\n- b\n"), HasSubstr("error: the manifest is not a mapping"));
  EXPECT_THROW(ReadHierarchyManifest("/nonexistent.yaml"), LoadError);
}

// Found by tests/fuzz (fuzz_hierarchy_manifest): an empty manifest was
// reported at line 0, and a key that is not a string escaped as yaml-cpp's
// exception instead of a LoadError.
TEST(HierarchyManifestTest, FuzzFindingsAreLoadErrorsWithALine) {
  const auto errors = [](const std::string& text) {
    try {
      ParseHierarchyManifest(text, "r.yaml", "/d");
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_THAT(errors(""), HasSubstr("r.yaml:1: error: the manifest is not a mapping"));
  EXPECT_THAT(errors("root: T\n[a, b]: c\n"), HasSubstr("r.yaml:2: error: a key is not a string"));
  EXPECT_THAT(errors("{x: 1}: 2\nroot: T\n"), HasSubstr("r.yaml:1: error: a key is not a string"));
}

TEST(LevelTest, NamesRoundTrip) {
  for (Level level :
       {Level::kTeamOrganizer, Level::kBehaviorCoordinator, Level::kBehaviorExecutor}) {
    EXPECT_EQ(ParseLevel(LevelName(level)), level);
  }
  EXPECT_FALSE(ParseLevel("coach").has_value());
  EXPECT_EQ(ActionPlaceMeaning(Level::kBehaviorCoordinator), "behaviour");
}

}  // namespace
}  // namespace petrel::cortex
