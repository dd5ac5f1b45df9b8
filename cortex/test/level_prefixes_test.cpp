// Tests for cortex/src/level_prefixes.cpp.

#include "petrel/cortex/level_prefixes.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "test_nets.h"

namespace petrel::cortex {
namespace {

using testing_nets::BuildNet;

const std::set<std::string> kNets{"RoleAttacker", "RoleDefender", "BehaviorStop", "TakeFoul"};
bool IsNet(const std::string& name) {
  return kNets.count(name) > 0;
}

TEST(LevelPrefixesTest, RewritesActionPlacesThatRunNets) {
  PetriNet net = BuildNet(R"(
    marking: action.RoleDefender predicate.NOT_Go Memory
    T1: action.RoleDefender + predicate.Go -> action.RoleAttacker#2 + predicate.Go
    T2: action.RoleAttacker#2 -> action.Stop + macro.TakeFoul
  )");
  const std::vector<PrefixChange> changes =
      ConvertToLevelPrefixes(&net, Level::kTeamOrganizer, IsNet);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].from, "action.RoleDefender");
  EXPECT_EQ(changes[0].to, "role.RoleDefender");
  EXPECT_EQ(changes[1].to, "role.RoleAttacker#2");
  const Place& attacker = net.place(net.GetPlace(changes[1].place_id));
  EXPECT_EQ(attacker.kind, PlaceKind::kRole);
  EXPECT_EQ(attacker.base_name, "RoleAttacker");
  // The primitive action, the macro, memories and predicates stay.
  EXPECT_EQ(net.place(net.GetPlace("action.Stop")).kind, PlaceKind::kAction);
  EXPECT_EQ(net.place(net.GetPlace("macro.TakeFoul")).kind, PlaceKind::kMacro);
  EXPECT_EQ(net.initial_marking()[net.GetPlace(changes[0].place_id)], 1);
  // Idempotent.
  EXPECT_TRUE(ConvertToLevelPrefixes(&net, Level::kTeamOrganizer, IsNet).empty());
}

TEST(LevelPrefixesTest, RoleNetsGetBehaviourPlacesAndBehaviourNetsStay) {
  PetriNet role = BuildNet("marking: action.BehaviorStop\nT1: action.BehaviorStop -> action.Kick");
  const auto changes = ConvertToLevelPrefixes(&role, Level::kBehaviorCoordinator, IsNet);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].to, "behavior.BehaviorStop");
  PetriNet behaviour = BuildNet("marking: action.BehaviorStop");
  EXPECT_TRUE(ConvertToLevelPrefixes(&behaviour, Level::kBehaviorExecutor, IsNet).empty());
}

}  // namespace
}  // namespace petrel::cortex
