// Tests for wisdom/src/predicates_commitment.cpp.
#include "petrel/wisdom/predicates_commitment.h"

#include <gtest/gtest.h>

#include "test_team.h"

namespace petrel::wisdom {
namespace {

using testing::kOurTeam;
using testing::Robot;
using testing::TestTeam;

// Robot 2 takes a static pass (R1), robot 3 and 4 may receive.
class CommitmentPredicatesTest : public ::testing::Test {
 protected:
  CommitmentPredicatesTest() : team_(4), r1_(team_.robot(2)), r2_(team_.robot(3)) {
    team_.Referee(RefereeCommandKind::kFreeKick, kOurTeam);
    team_.ShareWorldInfo();
    team_.Advance(0.1);
  }
  Time now() { return team_.clock().Now(); }
  Commitment* c(Robot& r) { return r.world.mutable_commitment(); }

  TestTeam team_;
  Robot& r1_;
  Robot& r2_;
};

TEST_F(CommitmentPredicatesTest, StaticPassStepByStep) {
  EXPECT_FALSE(r2_.Eval("RequestReceived"));
  c(r1_)->SendRequest(RelationalBehavior::kStaticPass, now());
  team_.DeliverCommitments();
  EXPECT_TRUE(r2_.Eval("RequestReceived"));
  EXPECT_TRUE(r2_.Eval("StaticPassRequest"));
  EXPECT_FALSE(r2_.Eval("DynamicPassRequest"));
  EXPECT_FALSE(r1_.Eval("RequestReceived"));
  EXPECT_FALSE(r1_.Eval("AcceptReceived"));

  c(r2_)->SendAccept(now(), {RelationalBehavior::kStaticPass});
  EXPECT_FALSE(r2_.Eval("RequestReceived"));  // answered: in the attempt now
  team_.DeliverCommitments();
  EXPECT_TRUE(r1_.Eval("AcceptReceived"));
  EXPECT_FALSE(r2_.Eval("ConfirmReceived"));

  c(r1_)->SendConfirm(3, now());
  EXPECT_FALSE(r1_.Eval("AcceptReceived"));  // chosen: no longer collecting
  team_.DeliverCommitments();
  EXPECT_TRUE(r2_.Eval("ConfirmReceived"));
  EXPECT_FALSE(r2_.Eval("RejectReceived"));
  EXPECT_FALSE(r1_.Eval("CommittedReceived"));

  c(r2_)->SendCommitted(now());
  team_.DeliverCommitments();
  EXPECT_TRUE(r1_.Eval("CommittedReceived"));
  EXPECT_FALSE(r1_.Eval("CommittedPartner"));  // R1 has not sent its own yet
  c(r1_)->SendCommitted(now());
  team_.DeliverCommitments();
  team_.ShareWorldInfo();
  EXPECT_TRUE(r1_.Eval("CommittedPartner"));
  EXPECT_TRUE(r2_.Eval("CommittedPartner"));
  EXPECT_TRUE(r2_.Eval("CommittedReceived"));
  EXPECT_FALSE(r1_.Eval("NotCommittedPartner"));
  EXPECT_FALSE(r1_.Eval("EndCommitmentMe"));

  // The foul is taken: the relational behaviour is over for both.
  team_.Referee(RefereeCommandKind::kStart);
  team_.Advance(1.0);
  r1_.world.RaiseSyncFlag(SyncFlag::kFoulTaken);
  EXPECT_TRUE(r1_.Eval("EndCommitmentMe"));
  EXPECT_FALSE(r2_.Eval("EndCommitmentMe"));
  team_.ShareWorldInfo();
  EXPECT_TRUE(r2_.Eval("EndCommitmentMe"));

  // CommitmentBreakingBC: StoppedCommitment reaches the partner.
  c(r1_)->SendStopped(now());
  team_.DeliverCommitments();
  EXPECT_TRUE(r2_.Eval("PartnerStoppedCommitment"));
  EXPECT_TRUE(r2_.Eval("NotCommittedPartner"));
  EXPECT_FALSE(r2_.Eval("CommittedPartner"));
  EXPECT_FALSE(r1_.Eval("PartnerStoppedCommitment"));
}

TEST_F(CommitmentPredicatesTest, RejectedCandidates) {
  Robot& r3 = team_.robot(4);
  c(r1_)->SendRequest(RelationalBehavior::kStaticPass, now());
  team_.DeliverCommitments();
  c(r2_)->SendAccept(now());
  c(r3)->SendAccept(now());
  team_.DeliverCommitments();
  c(r1_)->SendConfirm(3, now());
  team_.DeliverCommitments();
  EXPECT_TRUE(r3.Eval("RejectReceived"));
  EXPECT_FALSE(r3.Eval("ConfirmReceived"));
  EXPECT_FALSE(r3.Eval("ConfirmTimeExpired"));  // it got an answer
  EXPECT_TRUE(r2_.Eval("ConfirmReceived"));
}

TEST_F(CommitmentPredicatesTest, StaticRequestWaitsLongButStopsEarly) {
  c(r1_)->SendRequest(RelationalBehavior::kStaticPass, now());
  team_.ShareWorldInfo();
  team_.Advance(2.9);
  team_.ShareWorldInfo();
  EXPECT_FALSE(r1_.Eval("RequestTimeExpired"));
  team_.Advance(0.1);
  EXPECT_TRUE(r1_.Eval("RequestTimeExpired"));  // 3 s, the longer static-pass wait
  EXPECT_FALSE(r1_.Eval("AcceptReceived"));

  // The game starts: waiting is over at once.
  c(r1_)->SendRequest(RelationalBehavior::kStaticPass, now());
  team_.ShareWorldInfo();
  EXPECT_FALSE(r1_.Eval("RequestTimeExpired"));
  team_.Referee(RefereeCommandKind::kStart);
  EXPECT_TRUE(r1_.Eval("RequestTimeExpired"));
}

TEST_F(CommitmentPredicatesTest, StaticRequestStopsWhenAlone) {
  c(r1_)->SendRequest(RelationalBehavior::kStaticPass, now());
  EXPECT_FALSE(r1_.Eval("RequestTimeExpired"));  // the teammates run
  team_.Advance(1.1);                            // they fell silent
  EXPECT_TRUE(r1_.Eval("OnlyRobotRunning"));
  EXPECT_TRUE(r1_.Eval("RequestTimeExpired"));
}

TEST_F(CommitmentPredicatesTest, DynamicRequestHasNoTimer) {
  team_.Referee(RefereeCommandKind::kStart);
  c(r1_)->SendRequest(RelationalBehavior::kShortPass, now());
  for (int i = 0; i < 10; ++i) {
    team_.Advance(1.0);
    team_.ShareWorldInfo();
    EXPECT_FALSE(r1_.Eval("RequestTimeExpired")) << i;
  }
  // Any other relational behaviour waits request_wait (1 s).
  c(r1_)->SendRequest(RelationalBehavior::kCustom, now(), "Screen");
  team_.Advance(0.9);
  EXPECT_FALSE(r1_.Eval("RequestTimeExpired"));
  team_.Advance(0.1);
  EXPECT_TRUE(r1_.Eval("RequestTimeExpired"));
}

TEST_F(CommitmentPredicatesTest, ConfirmAndCommittedTimers) {
  c(r1_)->SendRequest(RelationalBehavior::kStaticPass, now());
  team_.DeliverCommitments();
  c(r2_)->SendAccept(now());
  team_.DeliverCommitments([](const CommitmentMessage&) { return true; });  // lost
  // R1 collects ACCEPTs for 3 s before it answers (step 3); R2 waits that
  // window and then its own 1 s.
  team_.Advance(3.9);
  EXPECT_FALSE(r2_.Eval("ConfirmTimeExpired"));
  team_.Advance(0.1);
  EXPECT_TRUE(r2_.Eval("ConfirmTimeExpired"));  // step 5: R2 gives up
  c(r2_)->Abandon(now());

  // A dynamic pass has no collection window: R2 waits 1 s after its ACCEPT.
  c(r1_)->SendRequest(RelationalBehavior::kShortPass, now());
  team_.DeliverCommitments();
  c(r2_)->SendAccept(now());
  team_.Advance(0.9);
  EXPECT_FALSE(r2_.Eval("ConfirmTimeExpired"));
  team_.Advance(0.1);
  EXPECT_TRUE(r2_.Eval("ConfirmTimeExpired"));
  c(r2_)->Abandon(now());
  c(r1_)->Abandon(now());
  EXPECT_FALSE(r2_.Eval("ConfirmTimeExpired"));

  // Step 6: R1 waits for COMMITTED after its CONFIRM.
  c(r1_)->SendRequest(RelationalBehavior::kStaticPass, now());
  team_.DeliverCommitments();
  c(r2_)->SendAccept(now());
  team_.DeliverCommitments();
  c(r1_)->SendConfirm(3, now());
  team_.DeliverCommitments();
  EXPECT_FALSE(r2_.Eval("ConfirmTimeExpired"));
  c(r2_)->SendCommitted(now());
  team_.DeliverCommitments([](const CommitmentMessage&) { return true; });  // lost
  team_.Advance(1.0);
  EXPECT_TRUE(r1_.Eval("CommittedTimeExpired"));
  EXPECT_TRUE(r2_.Eval("CommittedTimeExpired"));  // step 7: nor did R1's come
  EXPECT_FALSE(r1_.Eval("CommittedPartner"));
}

TEST_F(CommitmentPredicatesTest, NotCommittedWhenThePartnerIsGone) {
  c(r1_)->SendRequest(RelationalBehavior::kStaticPass, now());
  team_.DeliverCommitments();
  c(r2_)->SendAccept(now());
  team_.DeliverCommitments();
  c(r1_)->SendConfirm(3, now());
  team_.DeliverCommitments();
  c(r2_)->SendCommitted(now());
  team_.DeliverCommitments();
  c(r1_)->SendCommitted(now());
  team_.DeliverCommitments();
  team_.ShareWorldInfo();
  ASSERT_TRUE(r1_.Eval("CommittedPartner"));

  // The partner stops running.
  r2_.world.mutable_own()->running = false;
  team_.Advance(0.1);
  team_.ShareWorldInfo();
  EXPECT_TRUE(r1_.Eval("NotCommittedPartner"));
  EXPECT_TRUE(r1_.Eval("StopFoulCommitment"));
  EXPECT_TRUE(r1_.Eval("EndCommitmentMe"));
  r2_.world.mutable_own()->running = true;
  team_.Advance(0.1);
  team_.ShareWorldInfo();
  EXPECT_FALSE(r1_.Eval("NotCommittedPartner"));

  // The partner left without a word (its STOPPED was lost): its flag says so,
  // once we have waited longer than committed_wait.
  c(r2_)->SendStopped(now());
  team_.DeliverCommitments([](const CommitmentMessage&) { return true; });
  team_.Advance(0.1);
  team_.ShareWorldInfo();
  EXPECT_FALSE(r1_.Eval("NotCommittedPartner"));  // too early to tell from the flag
  team_.Advance(0.8);
  team_.ShareWorldInfo();
  EXPECT_TRUE(r1_.Eval("NotCommittedPartner"));
}

}  // namespace
}  // namespace petrel::wisdom
