// Tests for cortex/src/label.cpp.

#include "petrel/cortex/label.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace petrel::cortex {
namespace {

TEST(LabelTest, ClassifiesPlaceLabels) {
  struct Case {
    const char* label;
    PlaceKind kind;
    const char* base;
  };
  for (const Case& c :
       {Case{"action.Move2Ball", PlaceKind::kAction, "Move2Ball"},
        Case{"action.BehaviorStop#2", PlaceKind::kAction, "BehaviorStop"},
        Case{"predicate.SeeBall", PlaceKind::kPredicate, "SeeBall"},
        Case{"predicate.NOT_SeeBall", PlaceKind::kNegatedPredicate, "SeeBall"},
        Case{"macro.TakeFoul", PlaceKind::kMacro, "TakeFoul"},
        Case{"role.RoleAttacker", PlaceKind::kRole, "RoleAttacker"},
        Case{"behavior.BehaviorStop#2", PlaceKind::kBehavior, "BehaviorStop"},
        Case{"GOAL_REACHED", PlaceKind::kGoalReached, "GOAL_REACHED"},
        Case{"GOAL_NOT_REACHED", PlaceKind::kGoalNotReached, "GOAL_NOT_REACHED"},
        Case{"DynamicPassControl", PlaceKind::kMemory, "DynamicPassControl"},
        Case{"t10.2", PlaceKind::kMemory, "t10.2"}, Case{"P.3", PlaceKind::kMemory, "P.3"}}) {
    const LabelClass<PlaceKind> dut = ClassifyPlaceLabel(c.label);
    EXPECT_EQ(dut.kind, c.kind) << c.label;
    EXPECT_EQ(dut.base_name, c.base) << c.label;
    EXPECT_TRUE(dut.error.empty()) << c.label << ": " << dut.error;
  }
}

TEST(LabelTest, RejectsBadPlaceLabels) {
  EXPECT_EQ(ClassifyPlaceLabel("acton.Kick").error,
            "unknown place prefix 'acton.' in label 'acton.Kick'");
  EXPECT_FALSE(ClassifyPlaceLabel("event.Sent").error.empty());  // a transition prefix
  EXPECT_FALSE(ClassifyPlaceLabel("action.").error.empty());
  EXPECT_FALSE(ClassifyPlaceLabel("action.Move 2").error.empty());
  EXPECT_FALSE(ClassifyPlaceLabel("predicate.NOT_").error.empty());
  EXPECT_FALSE(ClassifyPlaceLabel("predicate.See#2").error.empty());  // one place per predicate
  EXPECT_EQ(ClassifyPlaceLabel("role.RoleAttacker(speed=1)").error,
            "role place 'role.RoleAttacker(speed=1)' has arguments");
  EXPECT_FALSE(ClassifyPlaceLabel("behavior.").error.empty());
}

TEST(LabelTest, ClassifiesTransitionLabels) {
  EXPECT_EQ(ClassifyTransitionLabel("T12").kind, TransitionKind::kImmediate);
  EXPECT_EQ(ClassifyTransitionLabel("t10.2").kind, TransitionKind::kImmediate);
  const LabelClass<TransitionKind> event = ClassifyTransitionLabel("event.FoulTaken#2");
  EXPECT_EQ(event.kind, TransitionKind::kEvent);
  EXPECT_EQ(event.base_name, "FoulTaken");
  for (const char* label :
       {"GOAL_REACHED", "GOAL_REACHED_2", "GOAL_REACHED#TakeFoul", "GOAL_REACHED1"}) {
    EXPECT_EQ(ClassifyTransitionLabel(label).kind, TransitionKind::kGoalReached) << label;
  }
  EXPECT_EQ(ClassifyTransitionLabel("GOAL_NOT_REACHED_x").kind, TransitionKind::kGoalNotReached);
  EXPECT_EQ(ClassifyTransitionLabel("GOAL_REACHEDX").kind, TransitionKind::kImmediate);
  EXPECT_FALSE(ClassifyTransitionLabel("action.Kick").error.empty());
  EXPECT_FALSE(ClassifyTransitionLabel("event.").error.empty());
}

TEST(LabelTest, NaturalOrderComparesNumbersByValue) {
  std::vector<std::string> labels = {"T10", "T2", "T1", "GOAL_REACHED", "T02", "a", "T2b"};
  std::sort(labels.begin(), labels.end(), NaturalLess);
  EXPECT_EQ(labels,
            (std::vector<std::string>{"GOAL_REACHED", "T1", "T02", "T2", "T2b", "T10", "a"}));
  EXPECT_FALSE(NaturalLess("T2", "T2"));
  EXPECT_TRUE(NaturalLess("T02", "T2") != NaturalLess("T2", "T02"));  // strict
}

TEST(LabelTest, FiresBeforeUsesPriorityThenNaturalOrder) {
  Transition a;
  a.name = "T10";
  a.id = "x";
  Transition b;
  b.name = "T9";
  b.id = "y";
  EXPECT_TRUE(FiresBefore(b, a));
  a.priority = 2;
  EXPECT_TRUE(FiresBefore(a, b));
}

TEST(LabelTest, KindsHaveNames) {
  EXPECT_EQ(PlaceKindName(PlaceKind::kNegatedPredicate), "negated_predicate");
  EXPECT_EQ(PlaceKindName(PlaceKind::kBehavior), "behavior");
  EXPECT_EQ(TransitionKindName(TransitionKind::kGoalNotReached), "goal_not_reached");
}

}  // namespace
}  // namespace petrel::cortex
