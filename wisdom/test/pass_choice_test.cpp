// Tests for wisdom/src/pass_choice.cpp and the predicate that uses it
// (ShortPassMoreLikely, predicates_pass.cpp).
#include "petrel/wisdom/pass_choice.h"

#include <gtest/gtest.h>

#include "test_team.h"

namespace petrel::wisdom {
namespace {

using testing::TestConfig;
using testing::TestTeam;

// Rows along the length from our goal line, X2 on the taker's side.
TEST(PassChoiceTest, SquaresFollowTheLengthAndTheTakersSide) {
  const FieldGeometry f;                          // 18 x 12 m: 6 m squares
  EXPECT_EQ(PassCell(f, {-8.0, 3.0}, true), 1);   // our third, the taker's (left) half: X2Y1
  EXPECT_EQ(PassCell(f, {-8.0, -3.0}, true), 0);  // the other half: X1Y1
  EXPECT_EQ(PassCell(f, {-8.0, -3.0}, false), 1);
  EXPECT_EQ(PassCell(f, {0.0, 0.0}, true), 3);    // the centre: X2Y2
  EXPECT_EQ(PassCell(f, {2.99, -1.0}, true), 2);  // X1Y2
  EXPECT_EQ(PassCell(f, {3.0, 1.0}, true), 5);    // their third: X2Y3
  EXPECT_EQ(PassCell(f, {50.0, -9.0}, true), 4);  // off the field: the nearest square
  EXPECT_EQ(PassCell(f, {-50.0, 9.0}, true), 1);
  EXPECT_STREQ(PassCellName(4), "X1Y3");
  EXPECT_STREQ(PassCellName(-1), "none");
  EXPECT_STREQ(PassCellName(6), "none");
  for (int c = -1; c < kPassCells; ++c) EXPECT_EQ(ParsePassCell(PassCellName(c)), c) << c;
  EXPECT_EQ(ParsePassCell("X3Y1"), std::nullopt);
  EXPECT_EQ(ParsePassCell(""), std::nullopt);
  FieldGeometry big;
  big.length = 24.0;
  EXPECT_EQ(PassCell(f, {-3.5, 0.0}, true), 1);    // our third on 18 m ...
  EXPECT_EQ(PassCell(big, {-3.5, 0.0}, true), 3);  // ... the middle one on 24 m
}

PassChoiceTable Table() {
  PassChoiceTable t;
  t.horizon_s = 10.0;
  for (auto& row : t.odds) row.fill({0.3, 0.2});  // short better everywhere ...
  t.odds[3][5] = {0.2, 0.6};                      // ... but from X2Y2 to X2Y3
  t.odds[3][1] = {0.4, 0.4};                      // a tie
  return t;
}

TEST(PassChoiceTest, TheTableDecidesUnderTheModelPolicy) {
  const PassChoiceTable t = Table();
  const FieldGeometry f;
  const PassOutlook o = ChoosePass(&t, PassChoicePolicy::kModel, f, {0.0, 0.0},
                                   std::make_pair(3, Vec2{4.0, 2.0}), Seconds(7.0));
  EXPECT_TRUE(o.valid);
  EXPECT_EQ(o.choice, RelationalBehavior::kLongPass);
  EXPECT_EQ(o.taker_cell, 3);
  EXPECT_EQ(o.receiver_cell, 5);
  EXPECT_EQ(o.receiver, 3);
  EXPECT_DOUBLE_EQ(o.p_short, 0.2);
  EXPECT_DOUBLE_EQ(o.p_long, 0.6);
  EXPECT_EQ(o.at, Seconds(7.0));
  // A tie goes to the short pass; so does every other square here.
  EXPECT_EQ(ChoosePass(&t, PassChoicePolicy::kModel, f, {0.0, 0.0},
                       std::make_pair(3, Vec2{-4.0, 2.0}), Seconds(7.0))
                .choice,
            RelationalBehavior::kShortPass);
  EXPECT_EQ(ChoosePass(&t, PassChoicePolicy::kModel, f, {0.0, 0.0},
                       std::make_pair(3, Vec2{4.0, -2.0}), Seconds(7.0))
                .choice,
            RelationalBehavior::kShortPass);
}

TEST(PassChoiceTest, FixedPoliciesAndMissingInputsNeedNoOdds) {
  const PassChoiceTable t = Table();
  const FieldGeometry f;
  const auto receiver = std::make_pair(3, Vec2{4.0, 2.0});
  const PassOutlook s = ChoosePass(&t, PassChoicePolicy::kAlwaysShort, f, {}, receiver, {});
  EXPECT_EQ(s.choice, RelationalBehavior::kShortPass);
  EXPECT_EQ(s.p_short, -1.0);
  EXPECT_EQ(s.policy, PassChoicePolicy::kAlwaysShort);
  EXPECT_EQ(ChoosePass(nullptr, PassChoicePolicy::kAlwaysLong, f, {}, receiver, {}).choice,
            RelationalBehavior::kLongPass);
  // The model without its table, or without a receiver: the thesis' short pass.
  const PassOutlook none = ChoosePass(nullptr, PassChoicePolicy::kModel, f, {}, receiver, {});
  EXPECT_EQ(none.choice, RelationalBehavior::kShortPass);
  EXPECT_EQ(none.p_long, -1.0);
  const PassOutlook alone = ChoosePass(&t, PassChoicePolicy::kModel, f, {}, std::nullopt, {});
  EXPECT_EQ(alone.choice, RelationalBehavior::kShortPass);
  EXPECT_EQ(alone.receiver, -1);
  EXPECT_EQ(alone.receiver_cell, -1);
}

TEST(PassChoiceTest, PolicyNamesRoundTrip) {
  for (PassChoicePolicy p :
       {PassChoicePolicy::kModel, PassChoicePolicy::kAlwaysShort, PassChoicePolicy::kAlwaysLong}) {
    EXPECT_EQ(ParsePassChoicePolicy(PassChoicePolicyName(p)), p);
  }
  EXPECT_FALSE(ParsePassChoicePolicy("longest").has_value());
}

// The predicate: the receiver is the nearest active field teammate (not the
// keeper), and the choice is remembered for the robot to publish.
TEST(PassChoiceTest, ShortPassMoreLikelyAsksTheTableForTheNearestFieldTeammate) {
  std::vector<WorldModelConfig> configs;
  for (int r = 1; r <= 4; ++r) {
    WorldModelConfig c = TestConfig(r);
    c.pass_choice_table = std::make_shared<PassChoiceTable>(Table());
    configs.push_back(c);
  }
  TestTeam team(configs);
  team.robot(1).Place({-1.0, 0.5, 0.0});  // the keeper, nearest: not a receiver
  team.robot(2).Place({0.0, 0.0, 0.0});   // the taker, on X2Y2
  team.robot(3).Place({4.0, 2.0, 0.0});   // X2Y3
  team.robot(4).Place({-6.0, 0.0, 0.0});
  team.ShareWorldInfo();
  auto& dut = team.robot(2);
  EXPECT_FALSE(dut.Eval("ShortPassMoreLikely"));
  const PassOutlook& o = dut.memory.pass_outlook;
  EXPECT_EQ(o.receiver, 3);
  EXPECT_EQ(o.choice, RelationalBehavior::kLongPass);
  EXPECT_DOUBLE_EQ(o.p_long, 0.6);
  EXPECT_EQ(o.at, team.clock().Now());
  // Robot 3 stops: robot 4 is the nearest now, and from X2Y2 to its square
  // the short pass is the better one.
  team.robot(3).world.mutable_own()->running = false;
  team.ShareWorldInfo();
  EXPECT_TRUE(dut.Eval("ShortPassMoreLikely"));
  EXPECT_EQ(dut.memory.pass_outlook.receiver, 4);
}

}  // namespace
}  // namespace petrel::wisdom
