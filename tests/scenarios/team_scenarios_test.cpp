// Whole-hierarchy scenarios: whole robots (robot::Robot: wisdom, the team's
// nets, the team actions, atlas's body) exchanging commitment messages and
// WorldInfo through the in-memory team network with seeded loss, on kinematic
// bodies with ideal devices, under a scripted referee
// (tests/scenarios/scenario_match.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "team_scenarios.h"

namespace petrel::scenarios {
namespace {

using namespace team;  // NOLINT(google-build-using-namespace): the shared team and checks

// The longest stretch during which more than one field player was the attacker.
double LongestSeveralAttackers(const ScenarioMatch& m, double from) {
  double longest = 0.0, since = -1.0;
  const std::size_t n = m.samples(kTaker).size();
  for (std::size_t i = 0; i < n; ++i) {
    const double t = wisdom::ToSeconds(m.samples(kTaker)[i].t);
    int attackers = 0;
    for (int r : {kTaker, kReceiver, 4, 5}) attackers += m.samples(r)[i].role == "RoleAttacker";
    if (t < from || attackers < 2) {
      since = -1.0;
      continue;
    }
    if (since < 0) since = t;
    longest = std::max(longest, t - since);
  }
  return longest;
}

//---------------------------------------------------------------------------------------------
// The static pass (thesis 2.5.1, 3.4.1)
//---------------------------------------------------------------------------------------------

TEST(StaticPass, TheCommitmentSucceedsAndTheTakerPassesToTheReceiver) {
  ScenarioMatch m(Team());
  PlayOurFreeKick(&m);

  // Steps 1-7: REQUEST (broadcast), ACCEPT, CONFIRM, COMMITTED both ways.
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kRequest, wisdom::kBroadcast), 1);
  EXPECT_EQ(Sent(m, kReceiver, CommitmentKind::kAccept, kTaker), 1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kConfirm, kReceiver), 1);
  EXPECT_EQ(Sent(m, kReceiver, CommitmentKind::kCommitted, kTaker), 1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kCommitted, kReceiver), 1);
  for (int d : kDefenders) {
    EXPECT_EQ(Sent(m, d, CommitmentKind::kAccept), 0) << "defender " << d << " answered";
  }
  const double taker_committed = m.FirstTime(kTaker, Committed);
  const double receiver_committed = m.FirstTime(kReceiver, Committed);
  ASSERT_GT(taker_committed, 0) << m.Trace(kTaker);
  ASSERT_GT(receiver_committed, 0) << m.Trace(kReceiver);

  // The relational behaviours with their synchronism points: the receiver
  // announces Ready2Receive at its position, the taker passes after START.
  EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorFoulTaker"));
  EXPECT_FALSE(m.RanBehavior(kTaker, "BehaviorFoulTakerAlone"));
  EXPECT_TRUE(m.RanBehavior(kReceiver, "BehaviorFoulReceiver"));
  const double ready = FirstAction(m, kReceiver, "SendReady2Receive");
  const double kick = FirstAction(m, kTaker, "Kick2Foul");
  ASSERT_GT(ready, 0);
  ASSERT_GT(kick, 0) << m.Trace(kTaker);
  EXPECT_LT(ready, kick);
  EXPECT_GE(kick, 6.0) << "kicked before START";
  // Nobody on the lane to the receiver: the direct pass (ChooseFoulPlay).
  EXPECT_LT(FirstAction(m, kTaker, "Dribble2PassLane"), 0) << m.Trace(kTaker);
  EXPECT_GT(FirstAction(m, kTaker, "SendFoulTaken"), kick);
  // The ball reached the receiver, and it counted the pass completed (the
  // match series' passes_completed); the taker held the ball but received none.
  EXPECT_LT(m.ClosestBallApproach(kReceiver, Seconds(kick), Seconds(kick + 4.0)), 0.5);
  EXPECT_EQ(m.robot(kReceiver).record().passes_received, 1) << m.Trace(kReceiver);
  EXPECT_EQ(m.robot(kTaker).record().passes_received, 0);

  // Both ended the commitment (EndCommitment: STOPPED) and went back to play.
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kStopped, kReceiver), 1);
  EXPECT_EQ(Sent(m, kReceiver, CommitmentKind::kStopped, kTaker), 1);
  EXPECT_EQ(m.samples(kTaker).back().commitment_role, CommitmentRole::kNone);
  EXPECT_EQ(m.samples(kReceiver).back().commitment_role, CommitmentRole::kNone);
  EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorBaseAttack") ||
              m.RanBehavior(kTaker, "BehaviorBaseSupport"));

  ExpectRolesFixedDuringAttempts(m, kTaker);
  ExpectRolesFixedDuringAttempts(m, kReceiver);
  EXPECT_LE(m.LongestOneSidedCommitment(), Seconds(0.1));
  ExpectCleanRun(m);
}

// The second behaviour for our set piece (issue 16): an opponent stands on the
// lane from the ball to where the receiver waits, so when the set piece starts
// the taker chooses the pass after a dribble (BehaviorFoulTaker's
// ChooseFoulPlay on NOT_FoulPassLaneClear): it carries the ball across the lane
// until it is clear, then passes, and the receiver gets the ball.
TEST(StaticPass, ABlockedLaneIsOpenedByADribbleBeforeThePass) {
  ScenarioMatch m(Team());
  // 0.9 m from the ball (2, -3) towards the receive position (2 m towards the
  // field's centre), 0.1 m to its side.
  m.world().AddOpponent({1.42, -2.32});
  PlayOurFreeKick(&m, 10.0);

  ASSERT_GT(m.FirstTime(kTaker, Committed), 0) << m.Trace(kTaker);
  EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorFoulTaker"));
  EXPECT_FALSE(m.RanBehavior(kTaker, "BehaviorFoulTakerAlone")) << m.Trace(kTaker);
  const double dribble = FirstAction(m, kTaker, "Dribble2PassLane");
  const double kick = FirstAction(m, kTaker, "Kick2Foul");
  ASSERT_GT(dribble, 6.0) << "no dribble after START\n" << m.Trace(kTaker);
  ASSERT_GT(kick, dribble) << m.Trace(kTaker);
  // The ball was carried away from the spot before the kick, and the kick
  // reached the receiver, who counted the pass completed.
  double carried = 0.0;
  for (const auto& [t, ball] : m.ball_track()) {
    if (wisdom::ToSeconds(t) <= kick)
      carried = std::max(carried, wisdom::Distance(ball, {2.0, -3.0}));
  }
  EXPECT_GT(carried, 0.5);
  // Kick2Foul turns to the receiver before it kicks; SendFoulTaken follows the kick.
  const double kicked = FirstAction(m, kTaker, "SendFoulTaken");
  ASSERT_GT(kicked, kick);
  EXPECT_LT(m.ClosestBallApproach(kReceiver, Seconds(kicked), Seconds(kicked + 4.0)), 0.5)
      << m.Trace(kReceiver);
  EXPECT_EQ(m.robot(kReceiver).record().passes_received, 1) << m.Trace(kReceiver);
  EXPECT_LE(m.LongestOneSidedCommitment(), Seconds(0.1));
  ExpectCleanRun(m);
}

// A static pass of three robots (issue 16, the thesis' "more than two
// robots"): static_pass_receivers 2. Robot 5 is the third nearest the ball
// and not the defender nearest our goal: the fallback receiver.
constexpr int kFallback = 5;

MatchConfig ThreeRobotTeam() {
  MatchConfig c = Team();
  c.static_pass_receivers = 2;
  for (RobotSpec& r : c.robots) {
    if (r.robot == kFallback) r.pose = r.start = {-3.5, -2.5, 0.0};
  }
  return c;
}

// Our free kick at (2, -3) with time for the fallback to reach its place.
void PlayOurFreeKickOfThree(ScenarioMatch* m) {
  m->world().PlaceBall({2.0, -3.0});
  m->Referee(RefereeCommandKind::kStop);
  m->RunFor(1.0);
  m->Referee(RefereeCommandKind::kFreeKick, For::kUs);
  m->RunFor(9.0);
  m->Referee(RefereeCommandKind::kStart);
  m->RunFor(8.0);
}

// The lane to the first receiver is blocked, the lane to the second is clear:
// the three commit (R1 confirms two, each COMMITTED to R1, R1's to both), and
// the taker passes to the fallback (PassToFallbackReceiver), which gets the
// ball; no dribble.
TEST(StaticPassOfThree, ABlockedLaneTurnsThePassToTheFallbackReceiver) {
  ScenarioMatch m(ThreeRobotTeam());
  m.world().AddOpponent({1.42, -2.32});  // on the lane to the first receiver
  PlayOurFreeKickOfThree(&m);

  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kConfirm, kReceiver), 1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kConfirm, kFallback), 1) << m.Trace(kFallback);
  EXPECT_EQ(Sent(m, kFallback, CommitmentKind::kCommitted, kTaker), 1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kCommitted, kReceiver), 1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kCommitted, kFallback), 1);
  EXPECT_EQ(Sent(m, 4, CommitmentKind::kAccept), 0) << "the last defender answered";
  const double committed = m.FirstTime(kTaker, Committed);
  ASSERT_GT(committed, 0) << m.Trace(kTaker);
  // R1 is committed only once both are: never before either receiver.
  EXPECT_GE(m.FirstTime(kReceiver, Committed), committed - 0.05);
  EXPECT_GE(m.FirstTime(kFallback, Committed), committed - 0.05);
  EXPECT_TRUE(m.RanBehavior(kFallback, "BehaviorFoulReceiver")) << m.Trace(kFallback);

  const double turned = FirstAction(m, kTaker, "PassToFallbackReceiver");
  const double kick = FirstAction(m, kTaker, "Kick2Foul");
  ASSERT_GT(turned, 10.0) << m.Trace(kTaker);
  ASSERT_GT(kick, turned) << m.Trace(kTaker);
  EXPECT_LT(FirstAction(m, kTaker, "Dribble2PassLane"), 0) << m.Trace(kTaker);
  const double kicked = FirstAction(m, kTaker, "SendFoulTaken");
  ASSERT_GT(kicked, kick);
  EXPECT_LT(m.ClosestBallApproach(kFallback, Seconds(kicked), Seconds(kicked + 4.0)), 0.5)
      << m.Trace(kFallback);
  EXPECT_EQ(m.robot(kFallback).record().passes_received, 1) << m.Trace(kFallback);
  EXPECT_EQ(m.robot(kReceiver).record().passes_received, 0);
  // Everyone left the commitment afterwards.
  for (int r : {kTaker, kReceiver, kFallback}) {
    EXPECT_EQ(m.samples(r).back().commitment_role, CommitmentRole::kNone) << r;
  }
  EXPECT_LE(m.LongestOneSidedCommitment(), Seconds(0.1));
  ExpectCleanRun(m);
}

// With both lanes clear the pass goes to the first receiver, as with two
// robots; the fallback waited at its place and both left the commitment.
TEST(StaticPassOfThree, AClearLaneKeepsThePassOnTheFirstReceiver) {
  ScenarioMatch m(ThreeRobotTeam());
  PlayOurFreeKickOfThree(&m);
  ASSERT_GT(m.FirstTime(kFallback, Committed), 0) << m.Trace(kFallback);
  EXPECT_GT(FirstAction(m, kFallback, "SendReady2Receive"), 0) << m.Trace(kFallback);
  EXPECT_LT(FirstAction(m, kTaker, "PassToFallbackReceiver"), 0) << m.Trace(kTaker);
  EXPECT_LT(FirstAction(m, kTaker, "Dribble2PassLane"), 0) << m.Trace(kTaker);
  EXPECT_EQ(m.robot(kReceiver).record().passes_received, 1) << m.Trace(kReceiver);
  EXPECT_EQ(m.robot(kFallback).record().passes_received, 0)
      << m.Trace(kTaker) << m.Trace(kFallback);
  for (int r : {kTaker, kReceiver, kFallback}) {
    EXPECT_EQ(m.samples(r).back().commitment_role, CommitmentRole::kNone) << r;
  }
  EXPECT_LE(m.LongestOneSidedCommitment(), Seconds(0.1));
  ExpectCleanRun(m);
}

// Committed only when all are: the fallback's COMMITTED is lost and its
// WorldInfo flag cannot replace it at R1, so R1's committed timer ends the
// attempt for all three with STOPPED, and the taker goes alone.
TEST(StaticPassOfThree, OnePartnersLostCommittedEndsTheAttemptForAll) {
  MatchConfig c = ThreeRobotTeam();
  ScenarioMatch m(c);
  m.channel().set_filter([](const robot::Delivery& e) {
    return !e.is_world_info && e.commitment.kind == CommitmentKind::kCommitted &&
           e.commitment.sender == kFallback;
  });
  PlayOurFreeKickOfThree(&m);

  ASSERT_EQ(Sent(m, kTaker, CommitmentKind::kConfirm, kFallback), 1) << m.Trace(kFallback);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kCommitted), 0) << m.Trace(kTaker);
  EXPECT_EQ(m.FirstTime(kTaker, Committed), -1.0);
  EXPECT_EQ(m.FirstTime(kReceiver, Committed), -1.0);
  EXPECT_EQ(m.FirstTime(kFallback, Committed), -1.0);
  const double confirmed = FirstAction(m, kTaker, "SendConfirm");
  const double stopped = FirstAction(m, kTaker, "SendStopped");
  ASSERT_GT(stopped, confirmed) << m.Trace(kTaker);
  EXPECT_NEAR(stopped - confirmed, wisdom::ToSeconds(c.timers.committed_wait), 0.1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kStopped, kReceiver), 1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kStopped, kFallback), 1);
  EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorFoulTakerAlone")) << m.Trace(kTaker);
  for (int r : {kReceiver, kFallback}) {
    EXPECT_FALSE(m.RanBehavior(r, "BehaviorFoulReceiver")) << r;
    EXPECT_EQ(m.samples(r).back().commitment_role, CommitmentRole::kNone) << r;
  }
  ExpectCleanRun(m);
}

TEST(StaticPass, FailsCleanlyWhenThePartnerNeverAnswersAndTheTakerGoesAlone) {
  ScenarioMatch m(Team());
  // Nothing a teammate says about commitments reaches the taker.
  m.channel().set_filter(
      [](const robot::Delivery& e) { return !e.is_world_info && e.receiver == kTaker; });
  PlayOurFreeKick(&m);

  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kRequest), 1);
  EXPECT_GE(Sent(m, kReceiver, CommitmentKind::kAccept), 1);  // it answered; the answer was lost
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kConfirm), 0);
  // The taker gives up at START (RequestTimeExpired) and withdraws its request.
  const double gave_up = FirstAction(m, kTaker, "SendStopped");
  ASSERT_GT(gave_up, 0) << m.Trace(kTaker);
  EXPECT_LE(gave_up, 6.0 + 0.1);
  EXPECT_EQ(m.FirstTime(kTaker, Committed), -1.0);
  EXPECT_EQ(m.FirstTime(kReceiver, Committed), -1.0);
  // The individual behaviour instead (thesis 3.4.1): BehaviorFoulTakerAlone.
  EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorFoulTakerAlone")) << m.Trace(kTaker);
  EXPECT_FALSE(m.RanBehavior(kTaker, "BehaviorFoulTaker"));
  const double kick = FirstAction(m, kTaker, "Kick");
  ASSERT_GT(kick, gave_up);
  EXPECT_GT(FirstAction(m, kTaker, "SendFoulTaken"), kick);
  EXPECT_GT(m.world().body(kTaker).kicks, 0);
  // The receiver's wait ended too (the withdrawal reached it), so its role is free again.
  EXPECT_EQ(m.samples(kReceiver).back().commitment_role, CommitmentRole::kNone)
      << m.Trace(kReceiver);
  EXPECT_FALSE(m.RanBehavior(kReceiver, "BehaviorFoulReceiver"));
  ExpectRolesFixedDuringAttempts(m, kTaker);
  ExpectRolesFixedDuringAttempts(m, kReceiver);
  ExpectCleanRun(m);
}

TEST(StaticPass, ALostConfirmEndsTheAttemptOnBothSides) {
  MatchConfig c = Team();
  ScenarioMatch m(c);
  m.channel().set_filter([](const robot::Delivery& e) {
    return !e.is_world_info && e.commitment.kind == CommitmentKind::kConfirm;
  });
  PlayOurFreeKick(&m);

  ASSERT_EQ(Sent(m, kTaker, CommitmentKind::kConfirm, kReceiver), 1);
  // R1 waits committed_wait for the COMMITTED that cannot come (step 6), then
  // tells R2, whose wait for the CONFIRM ends with it (or with its own timer).
  const double confirmed = FirstAction(m, kTaker, "SendConfirm");
  const double taker_stopped = FirstAction(m, kTaker, "SendStopped");
  ASSERT_GT(taker_stopped, confirmed) << m.Trace(kTaker);
  EXPECT_NEAR(taker_stopped - confirmed, wisdom::ToSeconds(c.timers.committed_wait), 0.1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kStopped, kReceiver), 1);
  const double receiver_left = m.FirstTime(kReceiver, [&](const Sample& s) {
    return wisdom::ToSeconds(s.t) > confirmed && s.commitment_role == CommitmentRole::kNone;
  });
  ASSERT_GT(receiver_left, 0) << m.Trace(kReceiver);
  EXPECT_LE(receiver_left - taker_stopped, 0.1);
  EXPECT_EQ(m.FirstTime(kTaker, Committed), -1.0);
  EXPECT_EQ(m.FirstTime(kReceiver, Committed), -1.0);
  // The set piece is taken alone.
  EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorFoulTakerAlone")) << m.Trace(kTaker);
  EXPECT_GT(m.world().body(kTaker).kicks, 0);
  EXPECT_EQ(m.samples(kTaker).back().commitment_role, CommitmentRole::kNone);
  EXPECT_EQ(m.samples(kReceiver).back().commitment_role, CommitmentRole::kNone);
  ExpectCleanRun(m);
}

TEST(StaticPass, APartnerSwitchedOffAfterCommittingIsLeftWithinTheBound) {
  for (const bool stopped_lost : {false, true}) {
    SCOPED_TRACE(stopped_lost ? "its STOPPED lost" : "its STOPPED delivered");
    MatchConfig c = Team();
    ScenarioMatch m(c);
    bool off = false;
    m.channel().set_filter([&](const robot::Delivery& e) {
      return stopped_lost && off && !e.is_world_info && e.sender == kReceiver;
    });
    m.world().PlaceBall({2.0, -3.0});
    m.Referee(RefereeCommandKind::kStop);
    m.RunFor(1.0);
    m.Referee(RefereeCommandKind::kFreeKick, For::kUs);
    ASSERT_TRUE(m.RunFor(5.0, [&] { return Committed(m.samples(kReceiver).back()); }));
    m.RunFor(0.5);
    // A human switches the receiver off: its tactic's SendStopped leaves the commitment.
    m.world().body(kReceiver).running = false;
    off = true;
    const double switched = m.seconds();
    m.RunFor(0.5);
    m.Referee(RefereeCommandKind::kStart);
    m.RunFor(8.0);

    EXPECT_TRUE(m.Ran(kReceiver, "SendStopped")) << m.Trace(kReceiver);
    const double taker_left = m.FirstTime(kTaker, [&](const Sample& s) {
      return wisdom::ToSeconds(s.t) > switched && s.commitment_role == CommitmentRole::kNone;
    });
    ASSERT_GT(taker_left, 0) << m.Trace(kTaker);
    EXPECT_LE(taker_left - switched, wisdom::ToSeconds(OneSidedBound(c))) << m.Trace(kTaker);
    EXPECT_LE(m.LongestOneSidedCommitment(), OneSidedBound(c));
    // The set piece is still taken: alone.
    EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorFoulTakerAlone")) << m.Trace(kTaker);
    EXPECT_GT(m.world().body(kTaker).kicks, 0);
    ExpectCleanRun(m);
  }
}

//---------------------------------------------------------------------------------------------
// The dynamic pass (thesis 3.4.2)
//---------------------------------------------------------------------------------------------

TEST(DynamicPass, ADroppedBallLeadsToAShortPass) {
  ScenarioMatch m(DroppedBallTeam());
  PlayDroppedBall(&m);

  // The attacker catches the ball after START and asks for a short pass
  // (DynamicPassConditionsOK: last was a dropped ball and it has the ball).
  const std::vector<SentMessage> requests = Requests(m);
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(requests[0].message.sender, kTaker);
  EXPECT_EQ(requests[0].message.behavior, RelationalBehavior::kShortPass);
  EXPECT_GE(wisdom::ToSeconds(requests[0].t), 4.0) << "asked before START";
  EXPECT_EQ(Sent(m, kReceiver, CommitmentKind::kAccept, kTaker), 1);
  // No CONFIRM in a dynamic pass: R1 commits the chosen partner at once.
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kConfirm), 0);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kCommitted, kReceiver), 1);
  EXPECT_EQ(Sent(m, kReceiver, CommitmentKind::kCommitted, kTaker), 1);
  ASSERT_GT(m.FirstTime(kTaker, Committed), 0) << m.Trace(kTaker);

  // Announced (DoingShortPass), then the relational behaviours: the taker
  // turns to the partner, waits for Ready2Receive, leaves the ball; the
  // receiver comes in front of it, catches the ball, announces the end.
  EXPECT_TRUE(m.Ran(kTaker, "SendDoingPass"));
  EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorDynamicPassTaker")) << m.Trace(kTaker);
  EXPECT_TRUE(m.RanBehavior(kReceiver, "BehaviorDynamicPassReceiver")) << m.Trace(kReceiver);
  const double ready = FirstAction(m, kReceiver, "SendReady2Receive");
  const double leave = FirstAction(m, kTaker, "MoveAwayFromBall");
  const double done = FirstAction(m, kTaker, "SendPassDone");
  const double caught = FirstAction(m, kReceiver, "SendDynamicPassEnded");
  ASSERT_GT(ready, 0);
  ASSERT_GT(leave, ready) << m.Trace(kTaker);
  ASSERT_GT(done, leave);
  ASSERT_GT(caught, done) << m.Trace(kReceiver);
  EXPECT_FALSE(m.Ran(kTaker, "Kick") && FirstAction(m, kTaker, "Kick") < caught)
      << "a short pass leaves the ball; it does not kick it";
  // The receiver holds the ball at the end of the pass, and plays on with it.
  const auto& rs = m.samples(kReceiver);
  const auto at_end = std::find_if(
      rs.begin(), rs.end(), [&](const Sample& s) { return wisdom::ToSeconds(s.t) >= caught; });
  ASSERT_NE(at_end, rs.end());
  EXPECT_TRUE(at_end->has_ball);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kStopped, kReceiver), 1);
  EXPECT_EQ(Sent(m, kReceiver, CommitmentKind::kStopped, kTaker), 1);
  // Only one short pass per dropped ball.
  EXPECT_EQ(
      Sent(m, kTaker, CommitmentKind::kRequest) + Sent(m, kReceiver, CommitmentKind::kRequest), 1);

  EXPECT_LE(m.LongestOneSidedCommitment(), Seconds(0.1));
  ExpectCleanRun(m);
}

// The Attacker's choice (issue 16) set to the long pass: after the same
// dropped ball it asks for a long pass, its receiver accepts, and the taker
// kicks the ball to it instead of leaving it; the pass is announced as long.
TEST(DynamicPass, AnAttackerThatChoosesTheLongPassKicksItToItsReceiver) {
  MatchConfig c = DroppedBallTeam();
  c.pass_choice = wisdom::PassChoicePolicy::kAlwaysLong;
  ScenarioMatch m(c);
  PlayDroppedBall(&m);

  const std::vector<SentMessage> requests = Requests(m);
  ASSERT_EQ(requests.size(), 1u);  // one pass per dropped ball, a long one too
  EXPECT_EQ(requests[0].message.sender, kTaker);
  EXPECT_EQ(requests[0].message.behavior, RelationalBehavior::kLongPass);
  EXPECT_EQ(Sent(m, kReceiver, CommitmentKind::kAccept, kTaker), 1);
  ASSERT_GT(m.FirstTime(kTaker, Committed), 0) << m.Trace(kTaker);
  EXPECT_TRUE(m.Ran(kTaker, "SendLongPassRequest"));
  EXPECT_FALSE(m.Ran(kTaker, "SendShortPassRequest"));
  EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorDynamicPassTaker")) << m.Trace(kTaker);
  EXPECT_TRUE(m.RanBehavior(kReceiver, "BehaviorDynamicPassReceiver")) << m.Trace(kReceiver);
  const double kick = FirstAction(m, kTaker, "Kick");
  const double caught = FirstAction(m, kReceiver, "SendDynamicPassEnded");
  ASSERT_GT(kick, 0) << m.Trace(kTaker);
  ASSERT_GT(caught, kick) << m.Trace(kReceiver);
  EXPECT_FALSE(m.Ran(kTaker, "MoveAwayFromBall")) << "a long pass is kicked, not left";
  // The choice is on the bus: the pass asked for, by the fixed policy.
  const wisdom::PassOutlook& o = m.robot(kTaker).last_published().pass_outlook;
  EXPECT_TRUE(o.valid);
  EXPECT_EQ(o.choice, RelationalBehavior::kLongPass);
  EXPECT_EQ(o.policy, wisdom::PassChoicePolicy::kAlwaysLong);
  EXPECT_EQ(o.receiver, kReceiver);
  ASSERT_EQ(m.robot(kTaker).record().pass_choices.size(), 1u);
  EXPECT_LE(m.LongestOneSidedCommitment(), Seconds(0.1));
  ExpectCleanRun(m);
}

TEST(DynamicPass, RolesStayFixedWhileTheBallChangesHands) {
  ScenarioMatch m(DroppedBallTeam());
  PlayDroppedBall(&m);

  // The receiver got nearer the ball than the attacker during the pass (it
  // caught it): left to the ranking the two would have swapped roles then.
  bool receiver_had_it_while_committed = false;
  for (const Sample& s : m.samples(kReceiver)) {
    receiver_had_it_while_committed |= Committed(s) && s.has_ball;
  }
  ASSERT_TRUE(receiver_had_it_while_committed) << m.Trace(kReceiver);
  ExpectRolesFixedDuringAttempts(m, kTaker);
  ExpectRolesFixedDuringAttempts(m, kReceiver);
  for (const auto& [attempt, roles] : RolesPerAttempt(m, kReceiver)) {
    EXPECT_EQ(*roles.begin(), "RoleSupporter");
  }
  for (const auto& [attempt, roles] : RolesPerAttempt(m, kTaker)) {
    EXPECT_EQ(*roles.begin(), "RoleAttacker");
  }
  // Once the commitment ended the roles were evaluated again: the robot with
  // the ball became the attacker.
  const double caught = FirstAction(m, kReceiver, "SendDynamicPassEnded");
  const auto& rs = m.samples(kReceiver);
  const auto after = std::find_if(rs.begin(), rs.end(), [&](const Sample& s) {
    return wisdom::ToSeconds(s.t) > caught && s.commitment_role == CommitmentRole::kNone &&
           !s.behavior.empty() && s.behavior != "BehaviorSendStopped";
  });
  ASSERT_NE(after, rs.end());
  EXPECT_EQ(after->role, "RoleAttacker") << m.Trace(kReceiver);
}

// The long pass (thesis 3.4.2, table 17): the team wants long passes
// (WeWantLongPass in every robot's configuration); the game runs (STOP, START)
// with the ball at (1, 0) just before the attacker, an opponent standing on
// the attacker's way to the goal at (3.5, 0), and the supporter starting at
// (3, 3.5).
MatchConfig LongPassTeam() {
  MatchConfig c = Team();
  c.we_want_long_pass = true;
  c.robots[1].pose = {0.0, -0.3, 0.0};
  c.robots[2].pose = {3.0, 3.5, -1.57};
  return c;
}
void PlayLongPass(ScenarioMatch* m, double after_start = 12.0) {
  m->world().AddOpponent({3.5, 0.0});
  m->world().PlaceBall({1.0, 0.0});
  m->Referee(RefereeCommandKind::kStop);
  m->RunFor(1.0);
  m->Referee(RefereeCommandKind::kStart);
  m->RunFor(after_start);
}

// The fastest the ball rolled in [from, to], from its track.
double FastestBall(const ScenarioMatch& m, double from, double to) {
  double fastest = 0.0;
  const auto& track = m.ball_track();
  for (std::size_t i = 1; i < track.size(); ++i) {
    const double t = wisdom::ToSeconds(track[i].first);
    if (t <= from || t > to) continue;
    const double dt = wisdom::ToSeconds(track[i].first - track[i - 1].first);
    fastest = std::max(fastest, wisdom::Distance(track[i].second, track[i - 1].second) / dt);
  }
  return fastest;
}

TEST(DynamicPass, TheSupporterAsksForALongPassAndTheAttackerKicksItToIt) {
  ScenarioMatch m(LongPassTeam());
  PlayLongPass(&m);

  // The receiver catches the ball at the end of the pass (SendDynamicPassEnded).
  const double caught = FirstAction(m, kReceiver, "SendDynamicPassEnded");
  ASSERT_GT(caught, 0) << m.Trace(kTaker) << "---\n" << m.Trace(kReceiver);

  // Table 17: the supporter, free 2-8 m from the attacker that holds the ball,
  // asks for a long pass once the game runs; the attacker, blocked on its way
  // to the goal, accepts. One request until the pass ended.
  int requests = 0;
  for (const SentMessage& s : m.sent()) {
    if (s.message.kind != CommitmentKind::kRequest || wisdom::ToSeconds(s.t) > caught) continue;
    ++requests;
    EXPECT_EQ(s.message.sender, kReceiver);
    EXPECT_EQ(s.message.behavior, RelationalBehavior::kLongPass);
    EXPECT_GE(wisdom::ToSeconds(s.t), 1.0) << "asked before START";
  }
  EXPECT_EQ(requests, 1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kAccept, kReceiver), 1);
  for (int d : kDefenders) {
    EXPECT_EQ(Sent(m, d, CommitmentKind::kAccept), 0) << "defender " << d << " answered";
  }
  // No CONFIRM in a dynamic pass: R1 (here the supporter) commits at once.
  for (int r : {kTaker, kReceiver}) EXPECT_EQ(Sent(m, r, CommitmentKind::kConfirm), 0);
  EXPECT_EQ(Sent(m, kReceiver, CommitmentKind::kCommitted, kTaker), 1);
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kCommitted, kReceiver), 1);
  ASSERT_GT(m.FirstTime(kTaker, Committed), 0) << m.Trace(kTaker);
  ASSERT_GT(m.FirstTime(kReceiver, Committed), 0) << m.Trace(kReceiver);

  // The relational behaviours: the receiver holds its place and announces
  // Ready2Receive; the attacker turns to it and only then kicks (a long pass
  // kicks, it does not leave the ball), then PassDone; the receiver catches it.
  EXPECT_TRUE(m.Ran(kTaker, "SendDoingPass"));
  EXPECT_TRUE(m.RanBehavior(kTaker, "BehaviorDynamicPassTaker")) << m.Trace(kTaker);
  EXPECT_TRUE(m.RanBehavior(kReceiver, "BehaviorDynamicPassReceiver")) << m.Trace(kReceiver);
  const double ready = FirstAction(m, kReceiver, "SendReady2Receive");
  const double turn = FirstAction(m, kTaker, "TurnAroundBallToPartner");
  const double kick = FirstAction(m, kTaker, "Kick");
  const double done = FirstAction(m, kTaker, "SendPassDone");
  ASSERT_GT(ready, 0) << m.Trace(kReceiver);
  ASSERT_GT(turn, 0) << m.Trace(kTaker);
  ASSERT_GT(kick, ready) << m.Trace(kTaker);
  EXPECT_GT(kick, turn);
  ASSERT_GT(done, kick);
  ASSERT_GT(caught, done);
  EXPECT_GT(m.world().body(kTaker).kicks, 0);
  EXPECT_FALSE(m.Ran(kTaker, "MoveAwayFromBall"));
  // A pass, not a shot: slow enough for the drum (below 2 m/s relative speed
  // where it arrives), and it reached the receiver.
  EXPECT_LT(FastestBall(m, kick, caught), 4.0);
  EXPECT_LT(m.ClosestBallApproach(kReceiver, Seconds(kick), Seconds(caught)), 0.5);
  EXPECT_LT(caught - kick, 3.0) << "the receiver chased the ball";
  const auto& rs = m.samples(kReceiver);
  const auto at_end = std::find_if(
      rs.begin(), rs.end(), [&](const Sample& s) { return wisdom::ToSeconds(s.t) >= caught; });
  ASSERT_NE(at_end, rs.end());
  EXPECT_TRUE(at_end->has_ball);
  // Both end the commitment (STOPPED).
  EXPECT_EQ(Sent(m, kTaker, CommitmentKind::kStopped, kReceiver), 1);
  EXPECT_EQ(Sent(m, kReceiver, CommitmentKind::kStopped, kTaker), 1);

  // Roles fixed during the attempt: the supporter asked, the attacker passed.
  ExpectRolesFixedDuringAttempts(m, kTaker);
  ExpectRolesFixedDuringAttempts(m, kReceiver);
  for (const auto& [attempt, roles] : RolesPerAttempt(m, kReceiver)) {
    if (std::get<0>(attempt) == kReceiver) {
      EXPECT_EQ(*roles.begin(), "RoleSupporter");
    }
  }
  for (const auto& [attempt, roles] : RolesPerAttempt(m, kTaker)) {
    if (std::get<0>(attempt) == kReceiver) {
      EXPECT_EQ(*roles.begin(), "RoleAttacker");
    }
  }
  // Once the attempt is over the receiver, holding the ball, is the attacker,
  // and stays it while it holds the ball.
  bool attacked = false;
  for (const Sample& s : rs) {
    if (wisdom::ToSeconds(s.t) <= caught || s.commitment_role != CommitmentRole::kNone) continue;
    if (!s.has_ball) break;
    if (s.behavior.empty() || s.behavior == "BehaviorSendStopped") continue;
    EXPECT_EQ(s.role, "RoleAttacker") << "t=" << wisdom::ToSeconds(s.t) << "\n"
                                      << m.Trace(kReceiver);
    attacked = true;
  }
  EXPECT_TRUE(attacked) << m.Trace(kReceiver);
  EXPECT_LE(LongestSeveralAttackers(m, 1.0), 0.1);

  EXPECT_LE(m.LongestOneSidedCommitment(), Seconds(0.1));
  ExpectCleanRun(m);
}

//---------------------------------------------------------------------------------------------
// The opponents' set pieces (thesis 3.3, table 9)
//---------------------------------------------------------------------------------------------

// The goalkeeper (BehaviorKeepGoal): a ball rolling at the goal mouth is
// intercepted (BallShotAtOwnGoal, InterceptBall) and kept out, not covered
// from a distance that lets the navigator step around it.
TEST(Keeper, InterceptsAShotAtTheGoalMouth) {
  MatchConfig c;
  c.robots = {{kKeeper, {-8.6, 0.0, 0.0}, {-8.6, 0.0, 0.0}, true},
              {kTaker, {4.0, -2.0, 0.0}, {-1.0, -2.0, 0.0}},
              {kReceiver, {4.0, 2.0, 0.0}, {-1.0, 2.0, 0.0}}};
  ScenarioMatch m(c);
  m.world().PlaceBall({6.0, 0.0});
  m.Referee(RefereeCommandKind::kStart);
  m.RunFor(2.0);  // the keeper covers the goal from the ball far away
  const double shot = m.seconds();
  m.world().PlaceBall({-4.5, 0.6}, {-4.0, -0.3});
  m.RunFor(3.0);
  const double intercept = FirstAction(m, kKeeper, "InterceptBall");
  EXPECT_GT(intercept, shot) << m.Trace(kKeeper);
  EXPECT_LT(intercept, shot + 0.3) << m.Trace(kKeeper);
  // The ball never crosses our goal line between the posts.
  const wisdom::FieldGeometry& field = m.world().params().field;
  for (const auto& [t, ball] : m.ball_track()) {
    if (wisdom::ToSeconds(t) < shot || ball.x > -field.half_length()) continue;
    ASSERT_GT(std::abs(ball.y), 0.5 * field.goal_width)
        << "the shot went in at t = " << wisdom::ToSeconds(t) << "\n"
        << m.Trace(kKeeper);
  }
  EXPECT_LT(m.ClosestBallApproach(kKeeper, Seconds(shot), Seconds(shot + 3.0)), 0.5)
      << m.Trace(kKeeper);
  ExpectCleanRun(m);
}

// The referee's STOP halts every robot in the tick it arrives, whatever the
// robot is doing: positioning, inside the static pass (taking, receiving,
// committed), in a dynamic pass, or playing on.
TEST(RefereeStop, EveryRobotCommandsZeroWheelsInTheTickItArrives) {
  for (const double after_start : {0.1, 0.3, 0.6, 1.0, 1.5, 2.0, 3.0, 4.5, 6.0, 8.0}) {
    for (const bool dropped_ball : {false, true}) {
      SCOPED_TRACE(std::string(dropped_ball ? "dropped ball" : "our free kick") + ", STOP " +
                   std::to_string(after_start) + " s after START");
      ScenarioMatch m(dropped_ball ? DroppedBallTeam() : Team());
      if (dropped_ball) {
        PlayDroppedBall(&m, after_start);
      } else {
        PlayOurFreeKick(&m, after_start);
      }
      const int numbers[] = {kKeeper, kTaker, kReceiver, kDefenders[0], kDefenders[1]};
      std::map<int, std::string> before;
      for (const int n : numbers) before[n] = m.samples(n).back().behavior;
      m.Referee(RefereeCommandKind::kStop);
      m.Step();
      for (const int n : numbers) {
        EXPECT_EQ(m.robot(n).body().last_wheels(), (std::array<double, 3>{0.0, 0.0, 0.0}))
            << "robot " << n << " was in " << before[n] << ", now in "
            << m.samples(n).back().behavior << " (" << m.samples(n).back().body_action << ")";
      }
    }
  }
}

TEST(OpponentFreeKick, EveryFieldPlayerDefendsAtTheRuleDistanceAndPlaysOnAfterTheKick) {
  ScenarioMatch m(Team());
  const wisdom::Vec2 ball{-3.0, 2.0};
  const wisdom::Vec2 own_goal = m.world().params().field.own_goal();
  const double rule = m.world().params().rules.set_piece_opponent_distance;
  m.world().AddOpponent({-2.5, 2.2});  // their taker, behind the ball
  m.world().PlaceBall(ball);
  m.Referee(RefereeCommandKind::kStop);
  m.RunFor(1.0);
  m.Referee(RefereeCommandKind::kFreeKick, For::kThem);
  const double freekick = m.seconds();

  // From ~4 s after FREEKICK until START every robot keeps the rule distance
  // from the ball, and the attacker stands between the ball and our goal.
  auto check_positions = [&] {
    SCOPED_TRACE("t=" + std::to_string(m.seconds()));
    int attackers = 0;
    for (int r : {kKeeper, kTaker, kReceiver, 4, 5}) {
      const wisdom::Pose2D& p = m.world().body(r).pose;
      EXPECT_GE(wisdom::Distance(p.position(), ball), rule)
          << "robot " << r << " at (" << p.x << ", " << p.y << ")\n"
          << m.Trace(r);
      const Sample& s = m.samples(r).back();
      if (r == kKeeper) continue;
      EXPECT_EQ(s.behavior, "BehaviorFoulDefend") << "robot " << r << "\n" << m.Trace(r);
      if (s.role != "RoleAttacker") continue;
      ++attackers;
      EXPECT_EQ(s.body_action, "Move2FreeKickDefendPosition") << m.Trace(r);
      EXPECT_LT(wisdom::Distance(p.position(), own_goal), wisdom::Distance(ball, own_goal))
          << "the attacker " << r << " at (" << p.x << ", " << p.y << ")";
    }
    EXPECT_EQ(attackers, 1);
  };
  m.RunFor(4.0);
  check_positions();
  m.RunFor(0.5);
  check_positions();
  // Every field player defended the whole time, from the tick after FREEKICK.
  for (int r : {kTaker, kReceiver, 4, 5}) {
    for (const Sample& s : m.samples(r)) {
      const double t = wisdom::ToSeconds(s.t);
      if (t <= freekick + 0.05) continue;
      ASSERT_EQ(s.behavior, "BehaviorFoulDefend") << "robot " << r << " at t=" << t << "\n"
                                                  << m.Trace(r);
    }
  }

  // START; a second later their taker kicks the ball towards our half.
  m.Referee(RefereeCommandKind::kStart);
  const double start = m.seconds();
  m.RunFor(1.0);
  m.world().PlaceBall(m.world().ball(), {-1.5, -1.0});
  const double kicked = m.seconds();
  m.RunFor(8.0);

  // The set piece is over (OppFoulTaken): the roles play on.
  bool attacked = false;
  for (int r : {kTaker, kReceiver, 4, 5}) {
    attacked |= m.FirstTime(r, [&](const Sample& s) {
      return wisdom::ToSeconds(s.t) > start && s.behavior == "BehaviorBaseAttack";
    }) > kicked;
    EXPECT_NE(m.samples(r).back().behavior, "BehaviorFoulDefend") << m.Trace(r);
  }
  EXPECT_TRUE(attacked);
  // One attacker at a time (a tick of overlap while the ball changes hands).
  EXPECT_LE(LongestSeveralAttackers(m, start), 0.1);
  // A defence is no pass: nobody asked or answered anything.
  EXPECT_TRUE(m.sent().empty()) << "robot " << m.sent().front().message.sender << " sent "
                                << wisdom::CommitmentKindName(m.sent().front().message.kind);
  ExpectCleanRun(m);
}

}  // namespace
}  // namespace petrel::scenarios
