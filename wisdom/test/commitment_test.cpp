// Tests for wisdom/src/commitment.cpp.
#include "petrel/wisdom/commitment.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace petrel::wisdom {
namespace {

constexpr const char* kTeam = "cyan";

// Delivers everything in @p from's outbox to each of @p to.
int Deliver(Commitment* from, std::vector<Commitment*> to, Time now) {
  const auto messages = from->TakeOutgoing();
  for (const auto& m : messages) {
    for (Commitment* c : to) c->Receive(m, now);
  }
  return static_cast<int>(messages.size());
}

TEST(CommitmentTest, StaticPassHandshake) {
  Commitment dut(kTeam, 2);  // R1, the taker
  Commitment r2(kTeam, 3);
  Commitment r3(kTeam, 4);
  EXPECT_EQ(dut.phase(), CommitmentPhase::kIdle);

  dut.SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  EXPECT_EQ(dut.phase(), CommitmentPhase::kRequesting);
  EXPECT_EQ(dut.role(), CommitmentRole::kRequester);
  ASSERT_EQ(dut.outgoing().size(), 1u);
  EXPECT_EQ(dut.outgoing()[0].kind, CommitmentKind::kRequest);
  EXPECT_EQ(dut.outgoing()[0].addressee, kBroadcast);
  EXPECT_EQ(Deliver(&dut, {&r2, &r3}, Seconds(1)), 1);
  ASSERT_EQ(r2.PendingRequests(Seconds(1)).size(), 1u);

  r2.SendAccept(Seconds(1.1));
  r3.SendAccept(Seconds(1.2));
  EXPECT_EQ(r2.phase(), CommitmentPhase::kAccepted);
  EXPECT_EQ(r2.partner(), 2);
  Deliver(&r2, {&dut, &r3}, Seconds(1.2));
  Deliver(&r3, {&dut, &r2}, Seconds(1.2));
  EXPECT_EQ(dut.acceptors(), (std::vector<int>{3, 4}));

  dut.SendConfirm(3, Seconds(2));
  const auto out = dut.outgoing();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, CommitmentKind::kConfirm);
  EXPECT_EQ(out[0].addressee, 3);
  EXPECT_EQ(out[1].kind, CommitmentKind::kReject);
  EXPECT_EQ(out[1].addressee, 4);
  EXPECT_EQ(dut.phase(), CommitmentPhase::kAwaitingCommitted);
  Deliver(&dut, {&r2, &r3}, Seconds(2));
  EXPECT_EQ(r2.phase(), CommitmentPhase::kMustCommit);
  EXPECT_TRUE(r2.confirm_received());
  EXPECT_EQ(r3.phase(), CommitmentPhase::kRejected);

  r2.SendCommitted(Seconds(2.1));
  EXPECT_EQ(r2.phase(), CommitmentPhase::kAwaitingCommitted);
  Deliver(&r2, {&dut}, Seconds(2.1));
  EXPECT_EQ(dut.phase(), CommitmentPhase::kMustCommit);
  dut.SendCommitted(Seconds(2.2));
  EXPECT_TRUE(dut.committed());
  EXPECT_EQ(dut.committed_since(), Seconds(2.2));
  Deliver(&dut, {&r2}, Seconds(2.25));
  EXPECT_TRUE(r2.committed());
  EXPECT_EQ(r2.committed_since(), Seconds(2.25));
}

TEST(CommitmentTest, DynamicPassHandshakeHasNoConfirm) {
  Commitment dut(kTeam, 2);  // R1, the attacker of a short pass
  Commitment r2(kTeam, 3);
  Commitment r3(kTeam, 4);
  dut.SendRequest(RelationalBehavior::kShortPass, Seconds(1));
  Deliver(&dut, {&r2, &r3}, Seconds(1));
  r2.SendAccept(Seconds(1.1), {RelationalBehavior::kShortPass, RelationalBehavior::kLongPass});
  r3.SendAccept(Seconds(1.1));
  Deliver(&r2, {&dut}, Seconds(1.1));
  Deliver(&r3, {&dut}, Seconds(1.1));

  dut.SendCommitted(Seconds(1.5), 3);
  const auto out = dut.outgoing();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, CommitmentKind::kCommitted);
  EXPECT_EQ(out[0].addressee, 3);
  EXPECT_EQ(out[1].kind, CommitmentKind::kReject);  // sent with the committed message
  EXPECT_EQ(out[1].addressee, 4);
  EXPECT_EQ(dut.phase(), CommitmentPhase::kAwaitingCommitted);
  Deliver(&dut, {&r2, &r3}, Seconds(1.5));
  EXPECT_EQ(r2.phase(), CommitmentPhase::kMustCommit);
  EXPECT_TRUE(r2.partner_committed());
  EXPECT_EQ(r3.phase(), CommitmentPhase::kRejected);

  r2.SendCommitted(Seconds(1.6));
  EXPECT_TRUE(r2.committed());  // R1's COMMITTED came first
  Deliver(&r2, {&dut}, Seconds(1.6));
  EXPECT_TRUE(dut.committed());
}

TEST(CommitmentTest, LateAcceptIsRejectedAtOnce) {
  Commitment dut(kTeam, 2);
  Commitment r2(kTeam, 3);
  Commitment late(kTeam, 5);
  dut.SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  Deliver(&dut, {&r2, &late}, Seconds(1));
  r2.SendAccept(Seconds(1));
  Deliver(&r2, {&dut}, Seconds(1));
  dut.SendConfirm(3, Seconds(2));
  dut.TakeOutgoing();
  const Time step = dut.last_step_time();

  late.SendAccept(Seconds(2.5));
  Deliver(&late, {&dut}, Seconds(2.5));
  const auto out = dut.TakeOutgoing();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, CommitmentKind::kReject);
  EXPECT_EQ(out[0].addressee, 5);
  EXPECT_EQ(dut.last_step_time(), step);  // the protocol timer is not restarted
  EXPECT_EQ(dut.acceptors(), (std::vector<int>{3}));
}

// R1 chose its partner and ended the attempt before a third robot's ACCEPT
// came: that robot is told no at once, instead of waiting for its confirm
// deadline (docs/protocol-model-check.md, three robots).
TEST(CommitmentTest, AnAcceptForAnAttemptThatIsOverIsRejected) {
  Commitment dut(kTeam, 2);
  Commitment r2(kTeam, 3);
  Commitment late(kTeam, 5);
  dut.SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  const std::uint32_t attempt = dut.attempt();
  Deliver(&dut, {&r2, &late}, Seconds(1));
  r2.SendAccept(Seconds(1));
  Deliver(&r2, {&dut}, Seconds(1));
  dut.SendConfirm(3, Seconds(2));
  Deliver(&dut, {&r2}, Seconds(2));
  dut.SendStopped(Seconds(3));
  Deliver(&dut, {&r2}, Seconds(3));
  EXPECT_FALSE(dut.active());

  late.SendAccept(Seconds(3.5));
  EXPECT_EQ(late.phase(), CommitmentPhase::kAccepted);
  Deliver(&late, {&dut}, Seconds(3.5));
  const auto out = dut.outgoing();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, CommitmentKind::kReject);
  EXPECT_EQ(out[0].addressee, 5);
  EXPECT_EQ(out[0].requester, 2);
  EXPECT_EQ(out[0].attempt, attempt);
  EXPECT_FALSE(dut.active());  // answering does not reopen the attempt
  Deliver(&dut, {&late}, Seconds(3.5));
  EXPECT_EQ(late.phase(), CommitmentPhase::kRejected);

  // An ACCEPT of an attempt R1 never made (a robot's restart) gets no answer.
  CommitmentMessage unknown = out[0];
  unknown.sender = 4;
  unknown.addressee = 2;
  unknown.kind = CommitmentKind::kAccept;
  unknown.attempt = attempt + 1;
  dut.Receive(unknown, Seconds(3.6));
  EXPECT_TRUE(dut.outgoing().empty());
}

TEST(CommitmentTest, MessagesOfOtherAttemptsAndRobotsAreIgnored) {
  Commitment dut(kTeam, 2);
  dut.SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  const std::uint32_t first = dut.attempt();
  dut.SendRequest(RelationalBehavior::kStaticPass, Seconds(2));
  EXPECT_NE(dut.attempt(), first);

  CommitmentMessage accept;
  accept.team = kTeam;
  accept.sender = 3;
  accept.addressee = 2;
  accept.kind = CommitmentKind::kAccept;
  accept.requester = 2;
  accept.attempt = first;  // an older attempt: told no
  dut.TakeOutgoing();
  dut.Receive(accept, Seconds(2.1));
  EXPECT_TRUE(dut.acceptors().empty());
  const auto no = dut.TakeOutgoing();
  ASSERT_EQ(no.size(), 1u);
  EXPECT_EQ(no[0].kind, CommitmentKind::kReject);
  EXPECT_EQ(no[0].attempt, first);

  accept.attempt = dut.attempt();
  accept.addressee = 4;  // for someone else
  dut.Receive(accept, Seconds(2.1));
  EXPECT_TRUE(dut.acceptors().empty());

  accept.addressee = 2;
  accept.team = "magenta";  // the other team
  dut.Receive(accept, Seconds(2.1));
  EXPECT_TRUE(dut.acceptors().empty());

  accept.team = kTeam;
  accept.sender = 2;  // our own echo
  dut.Receive(accept, Seconds(2.1));
  EXPECT_TRUE(dut.acceptors().empty());

  accept.sender = 3;
  dut.Receive(accept, Seconds(2.1));
  dut.Receive(accept, Seconds(2.2));  // a duplicate counts once
  EXPECT_EQ(dut.acceptors(), (std::vector<int>{3}));
}

TEST(CommitmentTest, PendingRequestsExpireAndOlderAttemptsDoNotReplaceNewer) {
  Commitment r1(kTeam, 2);
  Commitment dut(kTeam, 3);
  r1.SendRequest(RelationalBehavior::kLongPass, Seconds(1));
  const auto first = r1.TakeOutgoing();
  r1.SendRequest(RelationalBehavior::kLongPass, Seconds(1.5));
  const auto second = r1.TakeOutgoing();
  dut.Receive(second[0], Seconds(1.5));
  dut.Receive(first[0], Seconds(1.6));  // reordered: must not win
  ASSERT_TRUE(dut.NewestPendingRequest(Seconds(1.6)).has_value());
  EXPECT_EQ(dut.NewestPendingRequest(Seconds(1.6))->message.attempt, second[0].attempt);
  EXPECT_FALSE(dut.NewestPendingRequest(Seconds(1.6), {RelationalBehavior::kStaticPass}));
  EXPECT_TRUE(dut.NewestPendingRequest(Seconds(3.5)).has_value());
  EXPECT_FALSE(dut.NewestPendingRequest(Seconds(3.6)).has_value());  // 2 s lifetime
  EXPECT_THROW(dut.SendAccept(Seconds(3.6)), std::logic_error);
}

// A static-pass REQUEST lives as long as R1 collects ACCEPTs (3 s), so a
// receiver that becomes ready 2-3 s after it (still searching the ball,
// 3.4.1) can answer and be chosen.
TEST(CommitmentTest, AStaticPassRequestLivesAsLongAsTheRequesterCollectsAccepts) {
  Commitment r1(kTeam, 2);
  Commitment dut(kTeam, 3);
  r1.SendRequest(RelationalBehavior::kStaticPass, Seconds(10));
  Deliver(&r1, {&dut}, Seconds(10.01));
  ASSERT_TRUE(dut.NewestPendingRequest(Seconds(12.6), {RelationalBehavior::kStaticPass}));
  dut.SendAccept(Seconds(12.6), {RelationalBehavior::kStaticPass});
  Deliver(&dut, {&r1}, Seconds(12.61));
  EXPECT_EQ(r1.acceptors(), (std::vector<int>{3}));
  EXPECT_EQ(r1.timers().RequestLifetime(RelationalBehavior::kStaticPass),
            r1.timers().static_pass_request_wait);

  Commitment late(kTeam, 4);
  r1.SendRequest(RelationalBehavior::kStaticPass, Seconds(20));
  Deliver(&r1, {&late}, Seconds(20.01));
  EXPECT_FALSE(late.NewestPendingRequest(Seconds(23.02)).has_value());  // R1's window is over
}

// 3.4.2: R1 of a dynamic pass waits with no timer; it repeats its REQUEST,
// so a teammate that becomes ready long after the first one can accept.
TEST(CommitmentTest, ADynamicPassRequesterRepeatsItsRequestWhileItWaits) {
  Commitment r1(kTeam, 2);
  Commitment dut(kTeam, 3);
  r1.SendRequest(RelationalBehavior::kShortPass, Seconds(1));
  ASSERT_EQ(r1.TakeOutgoing().size(), 1u);  // the first REQUEST is lost
  std::vector<CommitmentMessage> repeats;
  for (int tick = 1; tick <= 250; ++tick) {  // 5 s at 50 Hz
    const Time now = Seconds(1.0 + 0.02 * tick);
    r1.Update(now);
    for (const CommitmentMessage& m : r1.TakeOutgoing()) {
      repeats.push_back(m);
      dut.Receive(m, now);
    }
  }
  ASSERT_EQ(repeats.size(), 5u);  // every second
  for (const CommitmentMessage& m : repeats) {
    EXPECT_EQ(m.kind, CommitmentKind::kRequest);
    EXPECT_EQ(m.attempt, r1.attempt());
  }
  EXPECT_EQ(r1.last_step_time(), Seconds(1));  // the protocol timers do not move
  ASSERT_TRUE(dut.NewestPendingRequest(Seconds(6)).has_value());
  dut.SendAccept(Seconds(6), {RelationalBehavior::kShortPass});
  Deliver(&dut, {&r1}, Seconds(6.01));
  EXPECT_EQ(r1.acceptors(), (std::vector<int>{3}));
  EXPECT_EQ(r1.first_accept_time(), Seconds(6.01));

  // A repeat that crosses the ACCEPT is not a new request for the accepter.
  r1.Update(Seconds(7));
  const auto crossing = r1.TakeOutgoing();
  ASSERT_EQ(crossing.size(), 1u);
  dut.Abandon(Seconds(7));
  dut.Receive(crossing[0], Seconds(7));
  EXPECT_FALSE(dut.NewestPendingRequest(Seconds(7)).has_value());

  // Once R1 chose its partner, or for a static pass, nothing repeats.
  r1.SendCommitted(Seconds(8), 3);
  r1.TakeOutgoing();
  r1.Update(Seconds(20));
  EXPECT_TRUE(r1.TakeOutgoing().empty());
  Commitment s(kTeam, 4);
  s.SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  s.TakeOutgoing();
  s.Update(Seconds(2.5));
  EXPECT_TRUE(s.TakeOutgoing().empty());
}

TEST(CommitmentTest, StoppedWithdrawsARequest) {
  Commitment r1(kTeam, 2);
  Commitment dut(kTeam, 3);
  r1.SendRequest(RelationalBehavior::kShortPass, Seconds(1));
  Deliver(&r1, {&dut}, Seconds(1));
  EXPECT_EQ(dut.PendingRequests(Seconds(1)).size(), 1u);
  r1.SendStopped(Seconds(1.2));  // no partner yet: broadcast
  EXPECT_FALSE(r1.active());
  Deliver(&r1, {&dut}, Seconds(1.2));
  EXPECT_TRUE(dut.PendingRequests(Seconds(1.2)).empty());
}

TEST(CommitmentTest, PartnerStoppedAndPartnerLeaving) {
  Commitment dut(kTeam, 2);
  Commitment r2(kTeam, 3);
  dut.SendRequest(RelationalBehavior::kShortPass, Seconds(1));
  Deliver(&dut, {&r2}, Seconds(1));
  r2.SendAccept(Seconds(1));
  Deliver(&r2, {&dut}, Seconds(1));
  dut.SendCommitted(Seconds(1), 3);
  Deliver(&dut, {&r2}, Seconds(1));
  r2.SendCommitted(Seconds(1));
  Deliver(&r2, {&dut}, Seconds(1));
  ASSERT_TRUE(dut.committed());
  ASSERT_TRUE(r2.committed());

  r2.SendStopped(Seconds(2));
  EXPECT_FALSE(r2.active());
  Deliver(&r2, {&dut}, Seconds(2));
  EXPECT_TRUE(dut.partner_stopped());
  EXPECT_EQ(dut.phase(), CommitmentPhase::kPartnerStopped);
  EXPECT_FALSE(dut.committed());
  dut.Abandon(Seconds(2.1));
  EXPECT_EQ(dut.phase(), CommitmentPhase::kIdle);
  EXPECT_TRUE(dut.TakeOutgoing().empty());  // Abandon sends nothing

  // A partner starting its own attempt has left ours.
  Commitment a(kTeam, 4);
  Commitment b(kTeam, 5);
  a.SendRequest(RelationalBehavior::kStaticPass, Seconds(3));
  Deliver(&a, {&b}, Seconds(3));
  b.SendAccept(Seconds(3));
  a.SendRequest(RelationalBehavior::kStaticPass, Seconds(4));
  Deliver(&a, {&b}, Seconds(4));
  EXPECT_TRUE(b.partner_stopped());
}

TEST(CommitmentTest, EpochChangesWhenAttemptsStartAndEnd) {
  Commitment dut(kTeam, 2);
  const auto e0 = dut.epoch();
  dut.SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  const auto e1 = dut.epoch();
  EXPECT_GT(e1, e0);
  EXPECT_EQ(dut.attempt_start(), Seconds(1));
  dut.SendStopped(Seconds(2));
  EXPECT_GT(dut.epoch(), e1);
  dut.SendStopped(Seconds(3));  // idle: nothing happens
  EXPECT_EQ(dut.TakeOutgoing().size(), 2u);
}

TEST(CommitmentTest, ActionsOutOfTurnThrow) {
  Commitment dut(kTeam, 2);
  EXPECT_THROW(dut.SendCommitted(Seconds(1)), std::logic_error);
  EXPECT_THROW(dut.SendConfirm(3, Seconds(1)), std::logic_error);
  EXPECT_THROW(dut.SendAccept(Seconds(1)), std::logic_error);
  dut.SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  EXPECT_THROW(dut.SendConfirm(3, Seconds(1)), std::logic_error);  // 3 did not accept
  EXPECT_THROW(dut.SendCommitted(Seconds(1), 3), std::logic_error);
}

TEST(CommitmentTest, PartnerFlagCompletesR2Only) {
  Commitment r1(kTeam, 2);
  Commitment dut(kTeam, 3);
  r1.SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  Deliver(&r1, {&dut}, Seconds(1));
  dut.SendAccept(Seconds(1));
  dut.NotePartnerCommittedFlag(Seconds(1));  // before our COMMITTED: no meaning
  EXPECT_FALSE(dut.partner_committed());
  Deliver(&dut, {&r1}, Seconds(1));
  r1.SendConfirm(3, Seconds(1.1));
  Deliver(&r1, {&dut}, Seconds(1.1));
  dut.SendCommitted(Seconds(1.2));
  Deliver(&dut, {&r1}, Seconds(1.2));
  r1.SendCommitted(Seconds(1.3));
  r1.TakeOutgoing();  // R1's COMMITTED is lost
  EXPECT_EQ(dut.phase(), CommitmentPhase::kAwaitingCommitted);
  dut.NotePartnerCommittedFlag(Seconds(1.4));  // but its flag came through WorldInfo
  EXPECT_TRUE(dut.committed());

  r1.NotePartnerCommittedFlag(Seconds(1.4));  // R1 cannot use flags
  EXPECT_TRUE(r1.committed());                // (it had the message anyway)
}

TEST(CommitmentTest, PhaseNames) {
  EXPECT_STREQ(CommitmentPhaseName(CommitmentPhase::kAwaitingCommitted), "AwaitingCommitted");
  EXPECT_STREQ(CommitmentPhaseName(CommitmentPhase::kPartnerStopped), "PartnerStopped");
}

//---- N partners: a static pass of three robots (issue 16) ---------------------------------

// R1 (2) requests; 3, 4 and 5 accept; R1 confirms 3 and 4 (3 the target) and
// rejects 5. Returns nothing: the four are left where the step put them.
void ConfirmTwo(Commitment* dut, Commitment* r2, Commitment* r3, Commitment* r4) {
  dut->SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  Deliver(dut, {r2, r3, r4}, Seconds(1));
  for (Commitment* r : {r2, r3, r4}) {
    r->SendAccept(Seconds(1.1));
    Deliver(r, {dut}, Seconds(1.1));
  }
  dut->SendConfirm(std::vector<int>{3, 4}, Seconds(2));
  Deliver(dut, {r2, r3, r4}, Seconds(2));
}

TEST(CommitmentTest, ThreeRobotsCommitWhenEveryPartnerHas) {
  Commitment dut(kTeam, 2);
  Commitment r2(kTeam, 3), r3(kTeam, 4), r4(kTeam, 5);
  ConfirmTwo(&dut, &r2, &r3, &r4);
  EXPECT_EQ(dut.partners(), (std::vector<int>{3, 4}));
  EXPECT_EQ(dut.partner(), 3);
  EXPECT_EQ(dut.fallback(), 4);
  EXPECT_EQ(r2.phase(), CommitmentPhase::kMustCommit);
  EXPECT_EQ(r3.phase(), CommitmentPhase::kMustCommit);
  EXPECT_EQ(r4.phase(), CommitmentPhase::kRejected);
  // Each CONFIRM tells its receiver its place: the target first, the fallback second.
  EXPECT_EQ(r2.confirm_rank(), 0);
  EXPECT_EQ(r3.confirm_rank(), 1);

  // One partner's COMMITTED is not enough.
  r2.SendCommitted(Seconds(2.1));
  Deliver(&r2, {&dut}, Seconds(2.1));
  EXPECT_FALSE(dut.partner_committed());
  EXPECT_EQ(dut.phase(), CommitmentPhase::kAwaitingCommitted);
  EXPECT_EQ(dut.committed_partners(), (std::vector<int>{3}));
  r3.SendCommitted(Seconds(2.2));
  Deliver(&r3, {&dut}, Seconds(2.2));
  EXPECT_TRUE(dut.partner_committed());
  EXPECT_EQ(dut.phase(), CommitmentPhase::kMustCommit);

  // R1's COMMITTED goes to both.
  dut.SendCommitted(Seconds(2.3));
  const auto out = dut.outgoing();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, CommitmentKind::kCommitted);
  EXPECT_EQ(out[0].addressee, 3);
  EXPECT_EQ(out[1].addressee, 4);
  EXPECT_TRUE(dut.committed());
  Deliver(&dut, {&r2, &r3}, Seconds(2.3));
  EXPECT_TRUE(r2.committed());
  EXPECT_TRUE(r3.committed());
}

TEST(CommitmentTest, APartnersStoppedIsPassedOnToTheOthers) {
  Commitment dut(kTeam, 2);
  Commitment r2(kTeam, 3), r3(kTeam, 4), r4(kTeam, 5);
  ConfirmTwo(&dut, &r2, &r3, &r4);
  for (Commitment* r : {&r2, &r3}) {
    r->SendCommitted(Seconds(2.1));
    Deliver(r, {&dut}, Seconds(2.1));
  }
  dut.SendCommitted(Seconds(2.2));
  Deliver(&dut, {&r2, &r3}, Seconds(2.2));
  ASSERT_TRUE(r3.committed());

  // The fallback leaves: R1 tells the first receiver in the same step, so
  // nobody is left in the pass alone.
  r3.SendStopped(Seconds(3));
  Deliver(&r3, {&dut}, Seconds(3));
  EXPECT_EQ(dut.phase(), CommitmentPhase::kPartnerStopped);
  const auto relay = dut.outgoing();
  ASSERT_EQ(relay.size(), 1u);
  EXPECT_EQ(relay[0].kind, CommitmentKind::kStopped);
  EXPECT_EQ(relay[0].addressee, 3);
  Deliver(&dut, {&r2}, Seconds(3));
  EXPECT_EQ(r2.phase(), CommitmentPhase::kPartnerStopped);

  // A second STOPPED (the net ends R1's side) is not relayed again.
  CommitmentMessage again;
  again.team = kTeam;
  again.sender = 3;
  again.addressee = 2;
  again.kind = CommitmentKind::kStopped;
  again.attempt = dut.attempt();
  again.requester = 2;
  again.stamp = Seconds(3.1);
  dut.Receive(again, Seconds(3.1));
  EXPECT_TRUE(dut.outgoing().empty());
}

TEST(CommitmentTest, R1sStoppedGoesToEveryPartner) {
  Commitment dut(kTeam, 2);
  Commitment r2(kTeam, 3), r3(kTeam, 4), r4(kTeam, 5);
  ConfirmTwo(&dut, &r2, &r3, &r4);
  dut.SendStopped(Seconds(2.5));
  Deliver(&dut, {&r2, &r3}, Seconds(2.5));
  EXPECT_FALSE(dut.active());
  EXPECT_EQ(r2.phase(), CommitmentPhase::kPartnerStopped);
  EXPECT_EQ(r3.phase(), CommitmentPhase::kPartnerStopped);
}

TEST(CommitmentTest, TheTargetTurnsToTheFallbackLocally) {
  Commitment dut(kTeam, 2);
  Commitment r2(kTeam, 3), r3(kTeam, 4), r4(kTeam, 5);
  ConfirmTwo(&dut, &r2, &r3, &r4);
  dut.ChooseTarget(4);
  EXPECT_EQ(dut.partner(), 4);
  EXPECT_EQ(dut.fallback(), 3);
  EXPECT_TRUE(dut.outgoing().empty());
  EXPECT_THROW(dut.ChooseTarget(5), std::logic_error);
  // Only R1 has a fallback.
  EXPECT_EQ(r2.fallback(), -1);
}

TEST(CommitmentTest, ConfirmRejectsPartnersThatAreNotAcceptors) {
  Commitment dut(kTeam, 2);
  Commitment r2(kTeam, 3);
  dut.SendRequest(RelationalBehavior::kStaticPass, Seconds(1));
  Deliver(&dut, {&r2}, Seconds(1));
  r2.SendAccept(Seconds(1.1));
  Deliver(&r2, {&dut}, Seconds(1.1));
  EXPECT_THROW(dut.SendConfirm(std::vector<int>{3, 4}, Seconds(2)), std::logic_error);
  EXPECT_THROW(dut.SendConfirm(std::vector<int>{3, 3}, Seconds(2)), std::logic_error);
  EXPECT_THROW(dut.SendConfirm(std::vector<int>{}, Seconds(2)), std::logic_error);
  EXPECT_TRUE(dut.partners().empty());
  dut.SendConfirm(std::vector<int>{3}, Seconds(2));
  EXPECT_EQ(dut.fallback(), -1);
}

}  // namespace
}  // namespace petrel::wisdom
