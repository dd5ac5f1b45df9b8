// Tests for wisdom/src/predicates_pass.cpp.
#include "petrel/wisdom/predicates_pass.h"

#include <gtest/gtest.h>

#include "test_team.h"

namespace petrel::wisdom {
namespace {

using testing::kOurTeam;
using testing::Robot;
using testing::TestTeam;

// Establishes a dynamic-pass commitment, R1 @p requester, R2 @p accepter
// (thesis 3.4.2: no confirmation; COMMITTED from R1 first).
void EstablishDynamicPass(TestTeam* team, Robot* requester, Robot* accepter,
                          RelationalBehavior behavior) {
  const Time now = team->clock().Now();
  requester->world.mutable_commitment()->SendRequest(behavior, now);
  team->DeliverCommitments();
  accepter->world.mutable_commitment()->SendAccept(now);
  team->DeliverCommitments();
  requester->world.mutable_commitment()->SendCommitted(now, accepter->world.robot());
  team->DeliverCommitments();
  accepter->world.mutable_commitment()->SendCommitted(now);
  team->DeliverCommitments();
  team->ShareWorldInfo();
}

Obstacle OpponentAt(Vec2 p) {
  Obstacle o;
  o.position = p;
  o.radius = 0.25;
  o.confidence = 1.0;
  return o;
}

// Robot 2 attacks from (0, 0) with the ball, robot 3 supports from (4, 2),
// robot 4 defends; robot 1 is the goalkeeper.
class PassTest : public ::testing::Test {
 protected:
  PassTest() : team_(4), attacker_(team_.robot(2)), supporter_(team_.robot(3)) {
    const Vec2 ball{0.3, 0.0};
    attacker_.Place({0.0, 0.0, 0.0});
    supporter_.Place({4.0, 2.0, Degrees(180.0)});
    team_.robot(4).Place({-6.0, 0.0, 0.0});
    team_.robot(1).Place({-8.5, 0.0, 0.0});
    for (int r = 2; r <= 4; ++r) team_.robot(r).See(ball);
    attacker_.world.mutable_own()->has_ball = true;
  }

  TestTeam team_;
  Robot& attacker_;
  Robot& supporter_;
};

TEST_F(PassTest, ShortPassConditionsAfterADroppedBall) {
  team_.ShareWorldInfo();
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));
  team_.Referee(RefereeCommandKind::kDropBall);
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));  // not started yet
  team_.Referee(RefereeCommandKind::kStart);
  team_.Advance(0.5);  // held since the first evaluation, for short_pass_hold
  EXPECT_TRUE(attacker_.Eval("ShortPassConditionsOK"));
  EXPECT_TRUE(attacker_.Eval("DynamicPassConditionsOK"));  // the attacker's pass
  EXPECT_FALSE(supporter_.Eval("ShortPassConditionsOK"));  // no ball
  attacker_.world.mutable_own()->has_ball = false;
  team_.Advance(0.5);
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));
  attacker_.world.mutable_own()->has_ball = true;
  team_.Referee(RefereeCommandKind::kStop);
  team_.Referee(RefereeCommandKind::kStart);
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));  // last was no dropped ball
}

// A robot that runs into the ball and pushes it on holds it for a moment: no
// short pass is asked for on that touch, only once the ball has been held
// for short_pass_hold (thesis Test02, docs/thesis-tests.md).
TEST_F(PassTest, AShortPassIsAskedForOnlyOnceTheBallIsHeld) {
  attacker_.world.mutable_own()->has_ball = false;
  team_.ShareWorldInfo();
  team_.Referee(RefereeCommandKind::kDropBall);
  team_.Referee(RefereeCommandKind::kStart);
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));
  team_.Advance(0.1);
  attacker_.world.mutable_own()->has_ball = true;  // the touch
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));
  team_.Advance(0.3);
  EXPECT_TRUE(attacker_.Eval("HasBall"));
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));
  attacker_.world.mutable_own()->has_ball = false;  // pushed on
  team_.Advance(0.1);
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));
  attacker_.world.mutable_own()->has_ball = true;  // caught again: held from now
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));
  team_.Advance(0.3);
  EXPECT_FALSE(attacker_.Eval("ShortPassConditionsOK"));
  team_.Advance(0.25);
  EXPECT_TRUE(attacker_.Eval("ShortPassConditionsOK"));
}

TEST_F(PassTest, LongPassConditions) {
  team_.Referee(RefereeCommandKind::kStart);
  team_.ShareWorldInfo();
  EXPECT_FALSE(supporter_.Eval("LongPassConditionsOK"));  // nobody wants it
  supporter_.world.set_we_want_long_pass(true);
  EXPECT_TRUE(supporter_.Eval("LongPassConditionsOK"));
  EXPECT_TRUE(supporter_.Eval("DynamicPassConditionsOK"));  // the supporter's pass
  EXPECT_FALSE(attacker_.Eval("LongPassConditionsOK"));     // it has the ball itself

  // The attacker itself shows up as an obstacle: that does not block the lane.
  supporter_.world.mutable_own()->obstacles = {OpponentAt({0.05, 0.0})};
  EXPECT_TRUE(supporter_.Eval("LongPassConditionsOK"));
  // A lane blocked for less than long_pass_release (an estimate's flicker) is
  // not: the conditions hold; blocked for longer, they fail.
  const auto blocked_for_good = [&](Vec2 opponent) {
    supporter_.world.mutable_own()->obstacles = {OpponentAt(opponent)};
    team_.Advance(0.1);
    const bool flicker = supporter_.Eval("LongPassConditionsOK");
    team_.Advance(0.25);
    const bool held = supporter_.Eval("LongPassConditionsOK");
    supporter_.world.mutable_own()->obstacles.clear();
    team_.Advance(0.05);
    const bool back = supporter_.Eval("LongPassConditionsOK");
    return flicker && !held && back;
  };
  EXPECT_TRUE(blocked_for_good({2.0, 1.0}));  // between them
  EXPECT_TRUE(blocked_for_good({6.5, 1.0}));  // towards the goal

  supporter_.Place({1.5, 0.5, 0.0});  // too close for a pass
  team_.Advance(0.35);
  team_.ShareWorldInfo();  // the attacker's WorldInfo fresh
  EXPECT_FALSE(supporter_.Eval("LongPassConditionsOK"));
  supporter_.Place({4.0, 2.0, 0.0});
  EXPECT_TRUE(supporter_.Eval("LongPassConditionsOK"));
  team_.Referee(RefereeCommandKind::kStop);  // at once, no hold
  EXPECT_FALSE(supporter_.Eval("LongPassConditionsOK"));
}

TEST_F(PassTest, AcceptConditionsFollowTheTables) {
  team_.Referee(RefereeCommandKind::kDropBall);
  team_.Referee(RefereeCommandKind::kStart);
  team_.ShareWorldInfo();
  EXPECT_FALSE(supporter_.Eval("DynamicPassRequest"));
  attacker_.world.mutable_commitment()->SendRequest(RelationalBehavior::kShortPass,
                                                    team_.clock().Now());
  team_.DeliverCommitments();
  EXPECT_TRUE(supporter_.Eval("DynamicPassRequest"));
  EXPECT_TRUE(supporter_.Eval("DynamicPassAcceptConditionsOK"));  // second closest
  EXPECT_TRUE(team_.robot(4).Eval("DynamicPassRequest"));
  EXPECT_FALSE(team_.robot(4).Eval("DynamicPassAcceptConditionsOK"));  // third
  EXPECT_FALSE(attacker_.Eval("DynamicPassRequest"));                  // its own request
  team_.Advance(2.5);
  EXPECT_FALSE(supporter_.Eval("DynamicPassRequest"));  // forgotten

  // Long pass: the attacker accepts only when the way to the goal is blocked.
  attacker_.world.mutable_commitment()->Abandon(team_.clock().Now());
  team_.ShareWorldInfo();
  supporter_.world.mutable_commitment()->SendRequest(RelationalBehavior::kLongPass,
                                                     team_.clock().Now());
  team_.DeliverCommitments();
  EXPECT_TRUE(attacker_.Eval("DynamicPassRequest"));
  EXPECT_FALSE(attacker_.Eval("DynamicPassAcceptConditionsOK"));
  attacker_.world.mutable_own()->obstacles = {OpponentAt({3.0, 0.1})};
  EXPECT_TRUE(attacker_.Eval("DynamicPassAcceptConditionsOK"));
  attacker_.world.mutable_own()->obstacles = {OpponentAt({6.0, 0.0})};  // beyond 4 m
  EXPECT_FALSE(attacker_.Eval("DynamicPassAcceptConditionsOK"));
  attacker_.world.mutable_own()->obstacles = {OpponentAt({3.0, 0.1})};
  attacker_.world.mutable_own()->has_ball = false;
  team_.Advance(0.5);
  EXPECT_FALSE(attacker_.Eval("DynamicPassAcceptConditionsOK"));
}

// The Attacker's own choice of a long pass (ShortPassMoreLikely false): the
// request comes from the robot with the ball, so its receiver accepts it as
// it would a short one (second closest to the ball), and nobody else does.
TEST_F(PassTest, ALongPassAskedForByTheBallHolderIsAcceptedByItsReceiver) {
  team_.Referee(RefereeCommandKind::kDropBall);
  team_.Referee(RefereeCommandKind::kStart);
  team_.ShareWorldInfo();
  attacker_.world.mutable_commitment()->SendRequest(RelationalBehavior::kLongPass,
                                                    team_.clock().Now());
  team_.DeliverCommitments();
  EXPECT_TRUE(supporter_.Eval("DynamicPassRequest"));
  EXPECT_TRUE(supporter_.Eval("DynamicPassAcceptConditionsOK"));       // second closest
  EXPECT_FALSE(team_.robot(4).Eval("DynamicPassAcceptConditionsOK"));  // third
  // The same request from a robot without the ball is the Supporter's: only
  // a ball holder with its way blocked accepts it.
  attacker_.world.mutable_commitment()->Abandon(team_.clock().Now());
  attacker_.world.mutable_own()->has_ball = false;
  team_.Advance(0.5);
  team_.ShareWorldInfo();
  attacker_.world.mutable_commitment()->SendRequest(RelationalBehavior::kLongPass,
                                                    team_.clock().Now());
  team_.DeliverCommitments();
  EXPECT_TRUE(supporter_.Eval("DynamicPassRequest"));
  EXPECT_FALSE(supporter_.Eval("DynamicPassAcceptConditionsOK"));
}

// A whole short pass after a dropped ball, with its synchronism points; the
// roles stay as they were while the ball travels to the receiver.
TEST_F(PassTest, ShortPassFlowWithRolesFixed) {
  team_.Referee(RefereeCommandKind::kDropBall);
  team_.Referee(RefereeCommandKind::kStart);
  team_.ShareWorldInfo();
  ASSERT_TRUE(attacker_.Eval("ShouldIGo"));
  ASSERT_TRUE(supporter_.Eval("ShouldISupport"));
  EstablishDynamicPass(&team_, &attacker_, &supporter_, RelationalBehavior::kShortPass);
  ASSERT_TRUE(attacker_.world.commitment().committed());
  ASSERT_TRUE(supporter_.world.commitment().committed());
  EXPECT_FALSE(attacker_.Eval("StopDynamicPass"));

  EXPECT_FALSE(supporter_.Eval("DoingShortPass"));
  attacker_.world.RaiseSyncFlag(SyncFlag::kDoingShortPass);
  EXPECT_TRUE(attacker_.Eval("DoingShortPass"));
  EXPECT_FALSE(attacker_.Eval("DoingLongPass"));
  team_.Advance(0.033);
  team_.ShareWorldInfo();
  EXPECT_TRUE(supporter_.Eval("DoingShortPass"));

  EXPECT_FALSE(attacker_.Eval("PartnerReady2Receive"));
  supporter_.world.RaiseSyncFlag(SyncFlag::kReady2Receive);
  team_.Advance(0.033);
  team_.ShareWorldInfo();
  EXPECT_TRUE(attacker_.Eval("PartnerReady2Receive"));

  EXPECT_FALSE(supporter_.Eval("PassDone"));
  attacker_.world.RaiseSyncFlag(SyncFlag::kPassDone);
  // The attacker moves away, the ball stays: the receiver is now closest.
  attacker_.Place({-1.5, 0.0, 0.0});
  attacker_.world.mutable_own()->has_ball = false;
  supporter_.Place({0.6, 0.0, Degrees(180.0)});
  team_.Advance(0.3);
  team_.ShareWorldInfo();
  EXPECT_TRUE(supporter_.Eval("PassDone"));
  EXPECT_TRUE(supporter_.Eval("ClosestToBall"));
  EXPECT_TRUE(supporter_.Eval("ShouldISupport"));  // fixed
  EXPECT_FALSE(supporter_.Eval("ShouldIGo"));
  EXPECT_TRUE(attacker_.Eval("ShouldIGo"));  // fixed

  EXPECT_FALSE(attacker_.Eval("DynamicPassEnded"));
  supporter_.world.mutable_own()->has_ball = true;
  supporter_.world.RaiseSyncFlag(SyncFlag::kDynamicPassEnded);
  EXPECT_TRUE(supporter_.Eval("DynamicPassEnded"));
  EXPECT_TRUE(supporter_.Eval("EndCommitmentMe"));
  team_.Advance(0.033);
  team_.ShareWorldInfo();
  EXPECT_TRUE(attacker_.Eval("DynamicPassEnded"));
  EXPECT_TRUE(attacker_.Eval("EndCommitmentMe"));
  EXPECT_TRUE(attacker_.world.short_pass_done());
  EXPECT_TRUE(supporter_.world.short_pass_done());

  // Commitment breaking: both stop; the roles are free again and no second
  // short pass is asked for.
  supporter_.world.mutable_commitment()->SendStopped(team_.clock().Now());
  attacker_.world.mutable_commitment()->SendStopped(team_.clock().Now());
  team_.DeliverCommitments();
  team_.Advance(0.033);
  team_.ShareWorldInfo();
  EXPECT_TRUE(supporter_.Eval("ShouldIGo"));
  EXPECT_FALSE(attacker_.Eval("ShouldIGo"));
  EXPECT_FALSE(supporter_.Eval("ShortPassConditionsOK"));
  EXPECT_FALSE(supporter_.Eval("DoingShortPass"));  // the attempt's flags are gone
  EXPECT_FALSE(supporter_.world.OwnFlag(SyncFlag::kDynamicPassEnded));
}

TEST_F(PassTest, IsTurnedToPartnerWithHysteresis) {
  team_.Referee(RefereeCommandKind::kStart);
  EXPECT_FALSE(attacker_.Eval("IsTurnedToPartner"));  // no partner
  supporter_.world.set_we_want_long_pass(true);
  EstablishDynamicPass(&team_, &supporter_, &attacker_, RelationalBehavior::kLongPass);
  const double bearing = Heading(Vec2{4.0, 2.0});
  attacker_.Place({0.0, 0.0, bearing + Degrees(15.0)});
  EXPECT_FALSE(attacker_.Eval("IsTurnedToPartner"));
  attacker_.Place({0.0, 0.0, bearing + Degrees(5.0)});
  EXPECT_TRUE(attacker_.Eval("IsTurnedToPartner"));
  attacker_.Place({0.0, 0.0, bearing - Degrees(15.0)});
  EXPECT_TRUE(attacker_.Eval("IsTurnedToPartner"));
  attacker_.Place({0.0, 0.0, bearing - Degrees(25.0)});
  EXPECT_FALSE(attacker_.Eval("IsTurnedToPartner"));
}

TEST_F(PassTest, StopDynamicPassWhenStoppedTimedOutOrTheBallIsLost) {
  EXPECT_TRUE(attacker_.Eval("StopDynamicPass"));  // no pass at all
  team_.Referee(RefereeCommandKind::kDropBall);
  team_.Referee(RefereeCommandKind::kStart);
  EstablishDynamicPass(&team_, &attacker_, &supporter_, RelationalBehavior::kShortPass);
  EXPECT_FALSE(attacker_.Eval("StopDynamicPass"));
  EXPECT_FALSE(attacker_.Eval("DynamicPassTimeOver"));

  // Time over: 10 s after both committed.
  for (int i = 0; i < 99; ++i) {
    team_.Advance(0.1);
    team_.ShareWorldInfo();
  }
  EXPECT_FALSE(attacker_.Eval("StopDynamicPass"));
  team_.Advance(0.1);
  team_.ShareWorldInfo();
  EXPECT_TRUE(attacker_.Eval("DynamicPassTimeOver"));
  EXPECT_TRUE(attacker_.Eval("StopDynamicPass"));
  EXPECT_TRUE(attacker_.Eval("EndCommitmentMe"));
}

TEST_F(PassTest, StopDynamicPassWhenTheGameStopsOrTheBallIsLost) {
  team_.Referee(RefereeCommandKind::kStart);
  EstablishDynamicPass(&team_, &attacker_, &supporter_, RelationalBehavior::kShortPass);
  EXPECT_FALSE(supporter_.Eval("StopDynamicPass"));
  for (int r = 2; r <= 4; ++r) team_.robot(r).Blind();  // nobody knows the ball
  team_.Advance(0.033);
  team_.ShareWorldInfo();
  EXPECT_TRUE(supporter_.Eval("StopDynamicPass"));
  attacker_.world.RaiseSyncFlag(SyncFlag::kPassDone);  // after the pass it may be lost
  team_.Advance(0.033);
  team_.ShareWorldInfo();
  EXPECT_FALSE(supporter_.Eval("StopDynamicPass"));
  team_.Referee(RefereeCommandKind::kStop);
  EXPECT_TRUE(supporter_.Eval("StopDynamicPass"));
  EXPECT_TRUE(attacker_.Eval("StopDynamicPass"));
}

TEST_F(PassTest, StopDynamicPassWhenThePartnerStops) {
  team_.Referee(RefereeCommandKind::kStart);
  EstablishDynamicPass(&team_, &attacker_, &supporter_, RelationalBehavior::kShortPass);
  EXPECT_FALSE(attacker_.Eval("StopDynamicPass"));
  supporter_.world.mutable_commitment()->SendStopped(team_.clock().Now());
  team_.DeliverCommitments();
  EXPECT_TRUE(attacker_.Eval("PartnerStoppedCommitment"));
  EXPECT_TRUE(attacker_.Eval("StopDynamicPass"));
  EXPECT_TRUE(attacker_.Eval("EndCommitmentMe"));
}

// 3.4.2: "the conditions to perform the pass are no longer met" - a taker that
// lost the ball to an opponent ends the pass rather than chasing it inside the
// commitment (with both roles fixed) until DynamicPassTimeOver.
TEST_F(PassTest, StopDynamicPassWhenAnOpponentTookTheBall) {
  team_.Referee(RefereeCommandKind::kDropBall);
  team_.Referee(RefereeCommandKind::kStart);
  EstablishDynamicPass(&team_, &attacker_, &supporter_, RelationalBehavior::kShortPass);
  ASSERT_TRUE(attacker_.world.commitment().committed());
  // An opponent next to the ball while the attacker holds it: still ours.
  attacker_.world.mutable_own()->obstacles = {OpponentAt({0.7, 0.0})};
  team_.Advance(0.033);
  team_.ShareWorldInfo();
  EXPECT_FALSE(attacker_.Eval("OpponentHasBall"));
  EXPECT_FALSE(attacker_.Eval("StopDynamicPass"));
  // The opponent takes it: the ball is off the attacker, at the opponent.
  attacker_.world.mutable_own()->has_ball = false;
  attacker_.See({1.2, 0.0});
  attacker_.world.mutable_own()->obstacles = {OpponentAt({1.5, 0.0})};
  team_.Advance(0.5);  // past HasBall's release delay
  team_.ShareWorldInfo();
  EXPECT_TRUE(attacker_.Eval("OpponentHasBall"));
  EXPECT_TRUE(attacker_.Eval("StopDynamicPass"));
  // Hysteresis: it stays lost until the opponent is clearly away.
  attacker_.world.mutable_own()->obstacles = {OpponentAt({1.75, 0.0})};
  EXPECT_TRUE(attacker_.Eval("OpponentHasBall"));
  attacker_.world.mutable_own()->obstacles = {OpponentAt({2.0, 0.0})};
  EXPECT_FALSE(attacker_.Eval("OpponentHasBall"));
}

// The long pass of Test03 (docs/thesis-tests.md) rolls past an opponent to
// the receiver: not the opponent's ball while it rolls, nor once it lies
// nearer to one of ours than to the opponent.
TEST_F(PassTest, APassRollingPastAnOpponentIsNotTheOpponentsBall) {
  team_.Referee(RefereeCommandKind::kStart);
  EstablishDynamicPass(&team_, &supporter_, &attacker_, RelationalBehavior::kLongPass);
  attacker_.world.mutable_own()->has_ball = false;
  attacker_.See({2.5, 1.2});
  attacker_.world.mutable_own()->ball.velocity = {2.0, 1.0};  // kicked to the supporter
  attacker_.world.mutable_own()->obstacles = {OpponentAt({2.5, 0.8})};
  team_.Advance(0.5);
  team_.ShareWorldInfo();
  EXPECT_FALSE(attacker_.Eval("OpponentHasBall"));
  EXPECT_FALSE(attacker_.Eval("StopDynamicPass"));
  // Stopped by the supporter's feet, 0.4 m from it and 0.45 m from the opponent.
  attacker_.See({3.6, 1.85});
  attacker_.world.mutable_own()->obstacles = {OpponentAt({3.45, 1.43})};
  team_.Advance(0.1);
  team_.ShareWorldInfo();
  EXPECT_FALSE(attacker_.Eval("OpponentHasBall"));
  // The same ball nearer the opponent than any of us: lost.
  attacker_.world.mutable_own()->obstacles = {OpponentAt({3.3, 1.85})};
  EXPECT_TRUE(attacker_.Eval("OpponentHasBall"));
}

}  // namespace
}  // namespace petrel::wisdom
