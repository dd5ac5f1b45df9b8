// Tests for cortex/src/hierarchy_loader.cpp.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/cortex/hierarchy.h"
#include "petrel/cortex/pnml.h"
#include "test_nets.h"

namespace petrel::cortex {
namespace {

using testing::ContainsRegex;
using testing::ElementsAre;
using testing::HasSubstr;
using testing_nets::AddNet;

class RecordingAction : public PrimitiveAction {
 public:
  void Start(ActionContext&) override {}
  void Step(ActionContext&) override {}
  void Stop(ActionContext&) override {}
};

InMemoryNetLibrary Tactic() {
  InMemoryNetLibrary library;
  AddNet(&library, "TacticBase", R"(
    marking: action.RoleDefender predicate.NOT_ShouldIGo
    T1: action.RoleDefender + predicate.ShouldIGo -> action.RoleAttacker + predicate.ShouldIGo
    T2: action.RoleAttacker + predicate.NOT_ShouldIGo -> action.RoleDefender + predicate.NOT_ShouldIGo
  )");
  AddNet(&library, "RoleDefender", "marking: action.BehaviorStop");
  AddNet(&library, "RoleAttacker", R"(
    marking: action.BehaviorStop predicate.NOT_GameStarted
    T1: action.BehaviorStop + predicate.GameStarted -> macro.TakeFoul + predicate.GameStarted
    GOAL_REACHED: macro.TakeFoul -> action.BehaviorStop
    GOAL_NOT_REACHED: macro.TakeFoul -> action.BehaviorStop
  )");
  AddNet(&library, "TakeFoul", R"(
    marking: action.BehaviorStop predicate.NOT_FoulTaken
    T1: action.BehaviorStop + predicate.FoulTaken -> GOAL_REACHED + predicate.FoulTaken
    T2: GOAL_NOT_REACHED -> GOAL_NOT_REACHED
  )");
  AddNet(&library, "BehaviorStop", "marking: action.Stop");
  return library;
}

TEST(HierarchyLoaderTest, BuildsEveryInstanceOfTheTree) {
  const InMemoryNetLibrary library = Tactic();
  const Hierarchy dut = HierarchyLoader(library, nullptr, nullptr).Load("TacticBase");
  std::vector<std::string> paths;
  for (int i = 0; i < dut.num_nodes(); ++i) paths.push_back(dut.node(i).path);
  // Children in place order; one instance per place that can start it.
  EXPECT_THAT(
      paths, ElementsAre("TacticBase", "TacticBase/RoleDefender",
                         "TacticBase/RoleDefender/BehaviorStop", "TacticBase/RoleAttacker",
                         "TacticBase/RoleAttacker/BehaviorStop", "TacticBase/RoleAttacker/TakeFoul",
                         "TacticBase/RoleAttacker/TakeFoul/BehaviorStop"));
  EXPECT_EQ(dut.node(0).level, Level::kTeamOrganizer);
  EXPECT_EQ(dut.node(3).level, Level::kBehaviorCoordinator);
  EXPECT_EQ(dut.node(5).level, Level::kBehaviorCoordinator);  // a macro stays at its level
  EXPECT_EQ(dut.node(6).level, Level::kBehaviorExecutor);
  EXPECT_EQ(dut.node(5).parent, 3);
  EXPECT_EQ(dut.node(5).file, "TakeFoul.pnml");
  EXPECT_THAT(dut.predicates(), ElementsAre("FoulTaken", "GameStarted", "ShouldIGo"));
  EXPECT_THAT(dut.actions(), ElementsAre("Stop"));
}

TEST(HierarchyLoaderTest, ListsEveryMissingNameAtOnce) {
  InMemoryNetLibrary library;
  AddNet(&library, "TacticBase", R"(
    marking: action.RoleAttacker predicate.NOT_ShouldIGo
    T1: action.RoleAttacker + predicate.ShouldIGo -> action.RoleGhost + predicate.ShouldIGo
  )");
  AddNet(&library, "RoleAttacker", R"(
    marking: action.BehaviorAttack
    T1: action.BehaviorAttack -> macro.Missing
  )");
  AddNet(&library, "BehaviorAttack", R"(
    marking: action.Kick predicate.NOT_HasBall
    T1: action.Kick + predicate.HasBall -> action.Dribble + predicate.HasBall
  )");
  PredicateRegistry predicates;
  predicates.Register("HasBall", [] { return false; });
  ActionRegistry actions;
  actions.Register<RecordingAction>("Kick");
  std::string errors;
  try {
    HierarchyLoader(library, &predicates, &actions).Load("TacticBase");
  } catch (const LoadError& e) {
    errors = e.what();
    EXPECT_EQ(e.diagnostics().size(), 4u) << errors;
  }
  // Each at the line of the first place naming it.
  EXPECT_THAT(errors, ContainsRegex("TacticBase.pnml:[0-9]+: error: predicate \\[ShouldIGo\\] "
                                    "not found"));
  // With an action registry, an action place of the old convention that names
  // neither a net nor an action says both.
  EXPECT_THAT(errors, ContainsRegex("TacticBase.pnml:[0-9]+: error: action \\[RoleGhost\\] not "
                                    "found \\(expected an action registered in the "
                                    "ActionRegistry, or a net of that name \\(the old "
                                    "convention's role place\\): a net named RoleGhost in "
                                    "memory\\)"));
  EXPECT_THAT(errors, ContainsRegex("RoleAttacker.pnml:[0-9]+: error: macro \\[Missing\\] not "
                                    "found"));
  EXPECT_THAT(errors, ContainsRegex("BehaviorAttack.pnml:[0-9]+: error: action \\[Dribble\\] "
                                    "not found \\(expected an action registered in the "
                                    "ActionRegistry\\)"));
}

// The thesis' future work: role. and behavior. places give the same tree as
// the old convention's action. places (Tactic() above).
TEST(HierarchyLoaderTest, LevelPrefixesBuildTheSameTree) {
  InMemoryNetLibrary library;
  AddNet(&library, "TacticBase", R"(
    marking: role.RoleDefender predicate.NOT_ShouldIGo
    T1: role.RoleDefender + predicate.ShouldIGo -> role.RoleAttacker + predicate.ShouldIGo
    T2: role.RoleAttacker + predicate.NOT_ShouldIGo -> role.RoleDefender + predicate.NOT_ShouldIGo
  )");
  AddNet(&library, "RoleDefender", "marking: behavior.BehaviorStop");
  AddNet(&library, "RoleAttacker", R"(
    marking: behavior.BehaviorStop predicate.NOT_GameStarted
    T1: behavior.BehaviorStop + predicate.GameStarted -> macro.TakeFoul + predicate.GameStarted
    GOAL_REACHED: macro.TakeFoul -> behavior.BehaviorStop
    GOAL_NOT_REACHED: macro.TakeFoul -> behavior.BehaviorStop
  )");
  AddNet(&library, "TakeFoul", R"(
    marking: behavior.BehaviorStop predicate.NOT_FoulTaken
    T1: behavior.BehaviorStop + predicate.FoulTaken -> GOAL_REACHED + predicate.FoulTaken
    T2: GOAL_NOT_REACHED -> GOAL_NOT_REACHED
  )");
  AddNet(&library, "BehaviorStop", "marking: action.Stop");
  const Hierarchy old = HierarchyLoader(Tactic(), nullptr, nullptr).Load("TacticBase");
  const Hierarchy dut = HierarchyLoader(library, nullptr, nullptr).Load("TacticBase");
  ASSERT_EQ(dut.num_nodes(), old.num_nodes());
  for (int i = 0; i < dut.num_nodes(); ++i) {
    EXPECT_EQ(dut.node(i).path, old.node(i).path);
    EXPECT_EQ(dut.node(i).level, old.node(i).level);
  }
  EXPECT_THAT(dut.actions(), ElementsAre("Stop"));
}

TEST(HierarchyLoaderTest, RefusesRoleAndBehaviourPlacesAtTheWrongLevel) {
  InMemoryNetLibrary library;
  AddNet(&library, "TacticBase", "marking: behavior.BehaviorStop");
  AddNet(&library, "RoleAttacker", "marking: role.RoleAttacker");
  AddNet(&library, "BehaviorStop", "marking: action.Stop");
  EXPECT_THAT(
      [&] { HierarchyLoader(library, nullptr, nullptr).Load("TacticBase"); },
      testing::ThrowsMessage<LoadError>(HasSubstr(
          "error: place behavior.BehaviorStop 'behavior.BehaviorStop' runs a behavior "
          "from a team_organizer net (expected role.<Name> places in team_organizer nets")));
  EXPECT_THAT(
      [&] {
        HierarchyLoader(library, nullptr, nullptr)
            .Load("RoleAttacker", Level::kBehaviorCoordinator);
      },
      testing::ThrowsMessage<LoadError>(HasSubstr("runs a role from a behavior_coordinator net")));
}

// RoleStop "should not be a role but a primitive action" (thesis, chapter 6):
// an action place of a TeamOrganizer net that names no net is the primitive
// action, checked against the registry like a behaviour's.
TEST(HierarchyLoaderTest, RunsPrimitiveActionsAboveTheBehaviourLevel) {
  InMemoryNetLibrary library;
  AddNet(&library, "TacticBase", R"(
    marking: action.Stop predicate.NOT_GameStarted
    T1: action.Stop + predicate.GameStarted -> role.RoleDefender + predicate.GameStarted
    T2: role.RoleDefender + predicate.NOT_GameStarted -> action.Stop + predicate.NOT_GameStarted
  )");
  AddNet(&library, "RoleDefender", "marking: behavior.BehaviorCover");
  AddNet(&library, "BehaviorCover", "marking: action.CoverGoal");
  ActionRegistry actions;
  actions.Register<RecordingAction>("Stop");
  actions.Register<RecordingAction>("CoverGoal");
  const Hierarchy dut = HierarchyLoader(library, nullptr, &actions).Load("TacticBase");
  EXPECT_EQ(dut.num_nodes(), 3);
  EXPECT_THAT(dut.actions(), ElementsAre("CoverGoal", "Stop"));
  // In the prefixes' convention (the net has role. places) an action place is
  // a primitive action also without a registry to check it against ...
  const Hierarchy unchecked = HierarchyLoader(library, nullptr, nullptr).Load("TacticBase");
  EXPECT_THAT(unchecked.actions(), ElementsAre("CoverGoal", "Stop"));
  // ... even when a net has its name: action. never runs a net there.
  AddNet(&library, "Stop", "marking: behavior.BehaviorCover");
  EXPECT_EQ(HierarchyLoader(library, nullptr, &actions).Load("TacticBase").num_nodes(), 3);
  EXPECT_EQ(HierarchyLoader(library, nullptr, nullptr).Load("TacticBase").num_nodes(), 3);

  // In the thesis' convention, without a registry, an action place above the
  // behaviour level that names no net is a missing role.
  InMemoryNetLibrary old;
  AddNet(&old, "TacticOld", R"(
    marking: action.Halt predicate.NOT_GameStarted
    T1: action.Halt + predicate.GameStarted -> action.RoleDefender + predicate.GameStarted
  )");
  AddNet(&old, "RoleDefender", "marking: action.BehaviorCover");
  AddNet(&old, "BehaviorCover", "marking: action.CoverGoal");
  EXPECT_THAT([&] { HierarchyLoader(old, nullptr, nullptr).Load("TacticOld"); },
              testing::ThrowsMessage<LoadError>(HasSubstr("role [Halt] not found")));
}

TEST(HierarchyLoaderTest, RefusesMacrosWithoutBothEnds) {
  InMemoryNetLibrary library;
  AddNet(&library, "Role", "marking: macro.Half");
  AddNet(&library, "Half", "T1: A -> GOAL_REACHED");
  EXPECT_THAT(
      [&] { HierarchyLoader(library, nullptr, nullptr).Load("Role", Level::kBehaviorCoordinator); },
      testing::ThrowsMessage<LoadError>(
          HasSubstr("Half.pnml: error: macro net [Half] has no GOAL_NOT_REACHED place")));
}

TEST(HierarchyLoaderTest, RefusesMacroCycles) {
  InMemoryNetLibrary library;
  AddNet(&library, "Role", "marking: macro.Ping");
  AddNet(&library, "Ping", "T1: macro.Pong -> GOAL_REACHED\nT2: GOAL_NOT_REACHED -> Idle");
  AddNet(&library, "Pong", "T1: macro.Ping -> GOAL_REACHED\nT2: GOAL_NOT_REACHED -> Idle");
  EXPECT_THAT(
      [&] { HierarchyLoader(library, nullptr, nullptr).Load("Role", Level::kBehaviorCoordinator); },
      testing::ThrowsMessage<LoadError>(HasSubstr("macro cycle: Role -> Ping -> Pong -> Ping")));
}

TEST(HierarchyLoaderTest, ReportsBadFilesAndAMissingRoot) {
  InMemoryNetLibrary library;
  library.Add("Broken", "<pnml><net id='x'>");
  EXPECT_THAT([&] { HierarchyLoader(library, nullptr, nullptr).Load("Broken"); },
              testing::ThrowsMessage<LoadError>(HasSubstr("Broken.pnml:1: error: malformed XML")));
  EXPECT_THAT([&] { HierarchyLoader(library, nullptr, nullptr).Load("Nothing"); },
              testing::ThrowsMessage<LoadError>(HasSubstr("root net [Nothing] not found")));
}

TEST(HierarchyLoaderTest, NamesInstancesOfTheSameNetByPlace) {
  InMemoryNetLibrary library;
  PetriNet role("Role");
  role.AddPlace("action.BehaviorStop", 1);
  Place second;
  second.id = "stop2";
  second.name = "action.BehaviorStop#2";
  role.AddPlace(second);
  library.Add("Role", WritePnml(role, PnmlDialect::kIso));
  AddNet(&library, "BehaviorStop", "marking: Idle");
  const Hierarchy dut =
      HierarchyLoader(library, nullptr, nullptr).Load("Role", Level::kBehaviorCoordinator);
  ASSERT_EQ(dut.num_nodes(), 3);
  EXPECT_EQ(dut.node(1).path, "Role/BehaviorStop#action.BehaviorStop");
  EXPECT_EQ(dut.node(2).path, "Role/BehaviorStop#stop2");
}

TEST(HierarchyLoaderTest, LoadsFromAManifestAndDirectories) {
  const std::string dir = std::string(PETREL_SOURCE_DIR) + "/cortex/test/data/hierarchy";
  const Hierarchy dut =
      HierarchyLoader::LoadManifest(ReadHierarchyManifest(dir + "/robot.yaml"), nullptr, nullptr);
  EXPECT_EQ(dut.node(0).net_name, "TacticBase");
  EXPECT_GT(dut.num_nodes(), 5);
  EXPECT_THAT(dut.node(0).file, HasSubstr("nets/TacticBase.xml"));
}

}  // namespace
}  // namespace petrel::cortex
