// Tests for wisdom/src/world_model.cpp.
#include "petrel/wisdom/world_model.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "test_team.h"

namespace petrel::wisdom {
namespace {

using testing::BallAt;
using testing::kOurTeam;
using testing::MateInfo;
using testing::TestConfig;

class WorldModelTest : public ::testing::Test {
 protected:
  ManualClock clock_{Seconds(100.0)};
  WorldModel dut_{TestConfig(2), &clock_};
};

TEST_F(WorldModelTest, NeedsAClock) {
  EXPECT_THROW(WorldModel(TestConfig(2), nullptr), std::invalid_argument);
}

TEST_F(WorldModelTest, TeammatesOlderThanOneSecondAreNotUsed) {
  dut_.OnWorldInfo(MateInfo(3, {1.0, 0.0, 0.0}));
  ASSERT_NE(dut_.FreshTeammate(3), nullptr);
  EXPECT_EQ(dut_.ActiveTeammates().size(), 1u);
  clock_.Advance(Seconds(1.0));
  EXPECT_NE(dut_.FreshTeammate(3), nullptr);  // exactly 1 s old: still used
  clock_.Advance(Seconds(0.001));
  EXPECT_EQ(dut_.FreshTeammate(3), nullptr);
  EXPECT_TRUE(dut_.ActiveTeammates().empty());
  EXPECT_EQ(dut_.teammates().size(), 1u);  // kept, just not used
  dut_.OnWorldInfo(MateInfo(3, {1.0, 0.0, 0.0}, 2));
  EXPECT_NE(dut_.FreshTeammate(3), nullptr);
}

TEST_F(WorldModelTest, OwnAndOtherTeamsInfoIsIgnored) {
  WorldInfo echo = MateInfo(2, {});
  dut_.OnWorldInfo(echo);
  WorldInfo opponent = MateInfo(3, {});
  opponent.team = "magenta";
  dut_.OnWorldInfo(opponent);
  EXPECT_TRUE(dut_.teammates().empty());
}

TEST_F(WorldModelTest, StoppedTeammatesAreFreshButNotActive) {
  WorldInfo stopped = MateInfo(3, {});
  stopped.running = false;  // stopped by its tactic: no role
  stopped.role.clear();
  dut_.OnWorldInfo(stopped);
  WorldInfo idle = MateInfo(4, {});
  idle.running = false;  // a robot that publishes a role but does not run
  dut_.OnWorldInfo(idle);
  EXPECT_NE(dut_.FreshTeammate(3), nullptr);
  EXPECT_NE(dut_.FreshTeammate(4), nullptr);
  EXPECT_TRUE(dut_.ActiveTeammates().empty());
}

TEST_F(WorldModelTest, ReorderedSamplesDoNotGoBackButARestartIsTaken) {
  dut_.OnWorldInfo(MateInfo(3, {1.0, 0.0, 0.0}, 50));
  dut_.OnWorldInfo(MateInfo(3, {2.0, 0.0, 0.0}, 49));  // late delivery
  EXPECT_EQ(dut_.FreshTeammate(3)->info.pose.x, 1.0);
  dut_.OnWorldInfo(MateInfo(3, {3.0, 0.0, 0.0}, 51));
  EXPECT_EQ(dut_.FreshTeammate(3)->info.pose.x, 3.0);
  WorldModel other(TestConfig(2), &clock_);
  other.OnWorldInfo(MateInfo(3, {1.0, 0.0, 0.0}, 5000));
  other.OnWorldInfo(MateInfo(3, {4.0, 0.0, 0.0}, 1));  // the sender rebooted
  EXPECT_EQ(other.FreshTeammate(3)->info.pose.x, 4.0);
}

TEST_F(WorldModelTest, GoalkeeperFromConfigOrFromItsInfo) {
  EXPECT_TRUE(dut_.IsGoalkeeper(1));
  EXPECT_FALSE(dut_.IsGoalkeeper(2));
  WorldInfo keeper = MateInfo(4, {});
  keeper.is_goalkeeper = true;
  dut_.OnWorldInfo(keeper);
  EXPECT_TRUE(dut_.IsGoalkeeper(4));
  EXPECT_FALSE(dut_.IsGoalkeeper(5));
}

TEST_F(WorldModelTest, TeamBallPrefersOwnThenMostConfidentActiveTeammate) {
  EXPECT_FALSE(dut_.BallOfTeam().has_value());
  WorldInfo a = MateInfo(3, {});
  a.ball = BallAt({1.0, 1.0}, 0.6);
  WorldInfo b = MateInfo(4, {});
  b.ball = BallAt({1.1, 1.0}, 0.8);
  WorldInfo c = MateInfo(5, {});
  c.ball = BallAt({5.0, 5.0}, 0.99);
  c.running = false;  // not used
  c.role.clear();
  dut_.OnWorldInfo(a);
  dut_.OnWorldInfo(b);
  dut_.OnWorldInfo(c);
  ASSERT_TRUE(dut_.BallOfTeam().has_value());
  EXPECT_EQ(dut_.BallOfTeam()->robot, 4);
  EXPECT_EQ(dut_.BallOfTeam()->position.x, 1.1);

  dut_.mutable_own()->ball = BallAt({2.0, 0.0}, 0.5);
  EXPECT_EQ(dut_.BallOfTeam()->robot, 2);

  // An estimate ages in transit: 0.8 s published age + 0.3 s since is too old.
  dut_.mutable_own()->ball = BallEstimate{};
  WorldInfo old = MateInfo(3, {}, 2);
  old.ball = BallAt({1.0, 1.0}, 0.9);
  old.ball.age = Seconds(0.8);
  dut_.OnWorldInfo(old);
  clock_.Advance(Seconds(0.3));
  dut_.OnWorldInfo(MateInfo(4, {}, 2));  // 4 lost the ball
  EXPECT_FALSE(dut_.BallOfTeam().has_value());
}

TEST_F(WorldModelTest, SetPieceFlagsDropAtTheNextEpisode) {
  dut_.RaiseSyncFlag(SyncFlag::kFoulTaken);
  EXPECT_TRUE(dut_.OwnFlag(SyncFlag::kFoulTaken));
  EXPECT_TRUE(dut_.NextWorldInfo().sync.test(SyncFlag::kFoulTaken));
  dut_.OnRefereeCommand(testing::Command(RefereeCommandKind::kStart));
  EXPECT_TRUE(dut_.OwnFlag(SyncFlag::kFoulTaken));  // START is no new episode
  dut_.OnRefereeCommand(testing::Command(RefereeCommandKind::kStop));
  EXPECT_FALSE(dut_.OwnFlag(SyncFlag::kFoulTaken));
  EXPECT_FALSE(dut_.NextWorldInfo().sync.test(SyncFlag::kFoulTaken));
}

TEST_F(WorldModelTest, RelationalFlagsDropWhenTheAttemptEnds) {
  Commitment* c = dut_.mutable_commitment();
  c->SendRequest(RelationalBehavior::kLongPass, dut_.now());
  dut_.RaiseSyncFlag(SyncFlag::kPassDone);
  dut_.RaiseSyncFlag(SyncFlag::kReady2Receive);  // inside a commitment: its scope
  EXPECT_TRUE(dut_.OwnFlag(SyncFlag::kPassDone));
  dut_.OnRefereeCommand(testing::Command(RefereeCommandKind::kStop));
  EXPECT_TRUE(dut_.OwnFlag(SyncFlag::kPassDone));  // the referee does not end it
  EXPECT_TRUE(dut_.OwnFlag(SyncFlag::kReady2Receive));
  c->SendStopped(dut_.now());
  EXPECT_FALSE(dut_.OwnFlag(SyncFlag::kPassDone));
  EXPECT_FALSE(dut_.OwnFlag(SyncFlag::kReady2Receive));
}

TEST_F(WorldModelTest, FlagsCanBeLoweredAndCommittedIsComputed) {
  dut_.RaiseSyncFlag(SyncFlag::kPenaltyTaken);
  dut_.LowerSyncFlag(SyncFlag::kPenaltyTaken);
  EXPECT_FALSE(dut_.OwnFlag(SyncFlag::kPenaltyTaken));
  EXPECT_THROW(dut_.RaiseSyncFlag(SyncFlag::kCommitted), std::invalid_argument);
  EXPECT_FALSE(dut_.OwnFlag(SyncFlag::kCommitted));

  dut_.set_we_want_long_pass(true);
  EXPECT_TRUE(dut_.we_want_long_pass());
  dut_.OnRefereeCommand(testing::Command(RefereeCommandKind::kStop));
  EXPECT_TRUE(dut_.OwnFlag(SyncFlag::kWeWantLongPass));  // persistent
  dut_.LowerSyncFlag(SyncFlag::kWeWantLongPass);
  EXPECT_FALSE(dut_.we_want_long_pass());
}

TEST_F(WorldModelTest, ATeammateFlagCountsOnlyFromARiseSeenSinceThen) {
  WorldInfo info = MateInfo(3, {}, 1);
  info.sync.set(SyncFlag::kFoulTaken);
  dut_.OnWorldInfo(info);  // high in the first sample: where did it come from?
  const TeammateRecord* r = dut_.FreshTeammate(3);
  EXPECT_FALSE(WorldModel::TeammateFlagRaisedSince(*r, SyncFlag::kFoulTaken, Time{0}));

  const Time epoch = dut_.now();
  clock_.Advance(Seconds(0.1));
  info.sequence = 2;  // still high from before the epoch: no rise seen
  dut_.OnWorldInfo(info);
  EXPECT_FALSE(WorldModel::TeammateFlagRaisedSince(*r, SyncFlag::kFoulTaken, epoch));

  clock_.Advance(Seconds(0.1));
  info.sequence = 3;
  info.sync.reset(SyncFlag::kFoulTaken);
  dut_.OnWorldInfo(info);
  clock_.Advance(Seconds(0.1));
  info.sequence = 4;
  info.sync.set(SyncFlag::kFoulTaken);
  dut_.OnWorldInfo(info);
  EXPECT_TRUE(WorldModel::TeammateFlagRaisedSince(*r, SyncFlag::kFoulTaken, epoch));
  EXPECT_FALSE(
      WorldModel::TeammateFlagRaisedSince(*r, SyncFlag::kFoulTaken, dut_.now() + Seconds(1)));
}

TEST_F(WorldModelTest, NextWorldInfoCarriesIdentityAndSequence) {
  dut_.mutable_own()->pose = {1.0, 2.0, 0.5};
  const WorldInfo a = dut_.NextWorldInfo();
  clock_.Advance(Seconds(0.1));
  const WorldInfo b = dut_.NextWorldInfo();
  EXPECT_EQ(a.team, kOurTeam);
  EXPECT_EQ(a.robot, 2);
  EXPECT_EQ(b.sequence, a.sequence + 1);
  EXPECT_EQ(b.stamp - a.stamp, Seconds(0.1));
  EXPECT_EQ(a.pose, (Pose2D{1.0, 2.0, 0.5}));
  EXPECT_FALSE(a.is_goalkeeper);
  WorldModel keeper(TestConfig(1), &clock_);
  EXPECT_TRUE(keeper.NextWorldInfo().is_goalkeeper);
}

TEST_F(WorldModelTest, SetPieceBallIsNotedAtStart) {
  dut_.OnRefereeCommand(testing::Command(RefereeCommandKind::kFreeKick, "magenta"));
  dut_.mutable_own()->ball = BallAt({3.0, 1.0});
  EXPECT_FALSE(dut_.set_piece_ball().has_value());
  dut_.OnRefereeCommand(testing::Command(RefereeCommandKind::kStart));
  ASSERT_TRUE(dut_.set_piece_ball().has_value());
  EXPECT_EQ(*dut_.set_piece_ball(), (Vec2{3.0, 1.0}));
  dut_.OnRefereeCommand(testing::Command(RefereeCommandKind::kStop));
  EXPECT_FALSE(dut_.set_piece_ball().has_value());
}

TEST_F(WorldModelTest, DefaultStartPositionsAreInOurHalfAndDistinct) {
  const WorldModelConfig config = TestConfig(2);
  for (int r = 1; r <= 5; ++r) {
    const Pose2D p = DefaultStartPosition(config, r);
    EXPECT_LT(p.x, 0.0) << r;
    EXPECT_TRUE(config.field.InField(p.position())) << r;
    for (int q = 1; q < r; ++q) {
      EXPECT_GT(Distance(p.position(), DefaultStartPosition(config, q).position()), 1.0);
    }
  }
  EXPECT_TRUE(config.field.InOwnGoalArea(DefaultStartPosition(config, 1).position()));
}

TEST(WorldModelTeamTest, PartnerFlagSettlesALostCommittedMessage) {
  testing::TestTeam team(3);
  auto& r1 = team.robot(2);
  auto& r2 = team.robot(3);
  r1.world.mutable_commitment()->SendRequest(RelationalBehavior::kStaticPass, team.clock().Now());
  team.DeliverCommitments();
  r2.world.mutable_commitment()->SendAccept(team.clock().Now());
  team.DeliverCommitments();
  team.ShareWorldInfo();  // both publish Committed low
  team.Advance(0.05);
  r1.world.mutable_commitment()->SendConfirm(3, team.clock().Now());
  team.DeliverCommitments();
  r2.world.mutable_commitment()->SendCommitted(team.clock().Now());
  team.DeliverCommitments();
  r1.world.mutable_commitment()->SendCommitted(team.clock().Now());
  team.DeliverCommitments([](const CommitmentMessage&) { return true; });  // lost
  EXPECT_TRUE(r1.world.commitment().committed());
  EXPECT_FALSE(r2.world.commitment().committed());
  team.Advance(0.05);
  team.ShareWorldInfo();
  EXPECT_TRUE(r2.world.commitment().committed());
}

}  // namespace
}  // namespace petrel::wisdom
