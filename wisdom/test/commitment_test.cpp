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
  accept.attempt = first;  // an older attempt
  dut.Receive(accept, Seconds(2.1));
  EXPECT_TRUE(dut.acceptors().empty());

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

}  // namespace
}  // namespace petrel::wisdom
