// Tests for services/robot/src/team_actions.cpp and event_relay.cpp.
#include "petrel/robot/team_actions.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "petrel/robot/event_relay.h"
#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::robot {
namespace {

using wisdom::CommitmentKind;
using wisdom::CommitmentMessage;
using wisdom::CommitmentPhase;
using wisdom::RelationalBehavior;
using wisdom::SyncFlag;

// The context a behaviour net gives its action: it knows some events by name
// and records which were raised.
class FakeContext final : public cortex::ActionContext {
 public:
  explicit FakeContext(std::vector<std::string> events) : events_(std::move(events)) {}
  std::uint64_t tick() const override { return 1; }
  cortex::Duration now() const override { return cortex::Duration{0}; }
  std::string_view action_name() const override { return "?"; }
  std::string_view net_path() const override { return "Test/Behavior"; }
  std::optional<cortex::EventId> FindEvent(std::string_view name) const override {
    for (std::size_t i = 0; i < events_.size(); ++i) {
      if (events_[i] == name) return cortex::EventId(static_cast<int>(i));
    }
    return std::nullopt;
  }
  void RaiseEvent(cortex::EventId event) override {
    raised.push_back(events_[static_cast<std::size_t>(event.value())]);
  }
  std::vector<std::string> raised;

 private:
  std::vector<std::string> events_;
};

wisdom::WorldModelConfig Config(int robot, int static_pass_receivers = 1) {
  wisdom::WorldModelConfig c;
  c.team = "cyan";
  c.robot = robot;
  c.goalkeeper = 1;
  c.static_pass_receivers = static_pass_receivers;
  return c;
}

wisdom::WorldInfo Mate(int robot, wisdom::Pose2D pose) {
  wisdom::WorldInfo w;
  w.team = "cyan";
  w.robot = robot;
  w.sequence = 1;
  w.pose = pose;
  w.motors_on = true;
  w.running = true;
  return w;
}

// One robot with its registry of team actions.
struct Robot {
  Robot(int number, const wisdom::Clock* clock, int static_pass_receivers = 1)
      : world(Config(number, static_pass_receivers), clock) {
    RegisterTeamActions(TeamActionEnvironment{&world, &relay, &failures}, &registry);
  }
  // Runs action @p name for one tick (Start, Step) and returns the events it raised.
  std::vector<std::string> Run(const std::string& name, int steps = 1) {
    FakeContext context(EventsOf(name));
    auto action = registry.Create(name);
    action->Start(context);
    for (int i = 0; i < steps; ++i) action->Step(context);
    action->Stop(context);
    return context.raised;
  }
  std::vector<std::string> EventsOf(const std::string& name) const {
    for (const auto& m : registry.manifests()) {
      if (m.name == name) return m.events;
    }
    return {};
  }
  wisdom::WorldModel world;
  EventRelay relay;
  std::vector<std::string> failures;
  cortex::ActionRegistry registry;
};

void Deliver(Robot* from, Robot* to) {
  for (const CommitmentMessage& m : from->world.TakeOutgoingCommitmentMessages()) {
    to->world.OnCommitmentMessage(m);
  }
}

TEST(TeamActionsTest, EveryActionIsRegisteredWithItsEvent) {
  wisdom::ManualClock clock;
  Robot dut(2, &clock);
  EXPECT_EQ(dut.registry.size(), TeamActionNames().size());
  for (const std::string& name : TeamActionNames()) {
    ASSERT_TRUE(dut.registry.Contains(name)) << name;
    EXPECT_GE(dut.EventsOf(name).size(), 1u) << name;
  }
  EXPECT_EQ(dut.EventsOf("SendFoulTaken"), std::vector<std::string>{"FoulTakenSent"});
  EXPECT_EQ(dut.EventsOf("AbandonCommitment"), std::vector<std::string>{"CommitmentAbandoned"});
  // The actions that can fail also declare the event they raise then.
  EXPECT_EQ(dut.EventsOf("SendConfirm"),
            (std::vector<std::string>{"ConfirmSent", "ConfirmFailed"}));
  EXPECT_EQ(dut.EventsOf("SendStaticPassAccept"),
            (std::vector<std::string>{"StaticPassAcceptSent", "StaticPassAcceptFailed"}));
}

TEST(TeamActionsTest, ActsOnceARunAndRaisesItsEventInTheNetAndTheRelay) {
  wisdom::ManualClock clock;
  Robot dut(2, &clock);
  EXPECT_EQ(dut.Run("SendStaticPassRequest", 3), std::vector<std::string>{"StaticPassRequestSent"});
  EXPECT_EQ(dut.relay.Take(), std::vector<std::string>{"StaticPassRequestSent"});
  EXPECT_TRUE(dut.relay.empty());
  const auto out = dut.world.TakeOutgoingCommitmentMessages();
  ASSERT_EQ(out.size(), 1u);  // three steps, one REQUEST
  EXPECT_EQ(out[0].kind, CommitmentKind::kRequest);
  EXPECT_EQ(out[0].behavior, RelationalBehavior::kStaticPass);
  EXPECT_EQ(dut.world.commitment().phase(), CommitmentPhase::kRequesting);
  // A new run (the place marked again) acts again: a new attempt.
  const std::uint32_t first = dut.world.commitment().attempt();
  dut.Run("SendStaticPassRequest");
  EXPECT_NE(dut.world.commitment().attempt(), first);
}

TEST(TeamActionsTest, RunsTheStaticPassProtocolBetweenTwoRobots) {
  wisdom::ManualClock clock;
  Robot r1(2, &clock), r2(3, &clock);
  r1.Run("SendStaticPassRequest");
  Deliver(&r1, &r2);
  EXPECT_EQ(r2.Run("SendStaticPassAccept"), std::vector<std::string>{"StaticPassAcceptSent"});
  Deliver(&r2, &r1);
  r1.world.OnWorldInfo(Mate(3, {1.0, 0.0, 0.0}));
  EXPECT_EQ(r1.Run("SendConfirm"), std::vector<std::string>{"ConfirmSent"});
  EXPECT_EQ(r1.world.commitment().partner(), 3);
  Deliver(&r1, &r2);
  EXPECT_TRUE(r2.world.commitment().confirm_received());
  EXPECT_EQ(r2.Run("SendCommitted"), std::vector<std::string>{"CommittedSent"});
  Deliver(&r2, &r1);
  EXPECT_EQ(r1.Run("SendCommitted"), std::vector<std::string>{"CommittedSent"});
  Deliver(&r1, &r2);
  EXPECT_TRUE(r1.world.commitment().committed());
  EXPECT_TRUE(r2.world.commitment().committed());
  // EndCommitment<Me>: STOPPED reaches the partner, both end.
  EXPECT_EQ(r1.Run("SendStopped"), std::vector<std::string>{"StoppedSent"});
  Deliver(&r1, &r2);
  EXPECT_EQ(r2.world.commitment().phase(), CommitmentPhase::kPartnerStopped);
  EXPECT_EQ(r2.Run("AbandonCommitment"), std::vector<std::string>{"CommitmentAbandoned"});
  EXPECT_FALSE(r1.world.commitment().active());
  EXPECT_FALSE(r2.world.commitment().active());
  EXPECT_TRUE(r1.failures.empty());
  EXPECT_TRUE(r2.failures.empty());
}

TEST(TeamActionsTest, TheDynamicPassCommitsWithoutConfirmAndAnnouncesThePass) {
  wisdom::ManualClock clock;
  Robot attacker(2, &clock), supporter(3, &clock);
  attacker.Run("SendShortPassRequest");
  Deliver(&attacker, &supporter);
  supporter.Run("SendDynamicPassAccept");
  Deliver(&supporter, &attacker);
  EXPECT_EQ(attacker.Run("SendCommitted"), std::vector<std::string>{"CommittedSent"});
  EXPECT_EQ(attacker.world.commitment().partner(), 3);
  Deliver(&attacker, &supporter);
  supporter.Run("SendCommitted");
  Deliver(&supporter, &attacker);
  EXPECT_TRUE(attacker.world.commitment().committed());
  EXPECT_TRUE(supporter.world.commitment().committed());
  EXPECT_EQ(attacker.Run("SendDoingPass"), std::vector<std::string>{"DoingPassSent"});
  EXPECT_TRUE(attacker.world.OwnFlag(SyncFlag::kDoingShortPass));
  EXPECT_FALSE(attacker.world.OwnFlag(SyncFlag::kDoingLongPass));
}

// A team action that cannot do its work raises its failure event (in the net
// and one level up, so the net that waits for it can leave) and says why.
TEST(TeamActionsTest, AnActionThatCannotWorkRaisesItsFailureEventAndSaysWhy) {
  wisdom::ManualClock clock;
  Robot dut(3, &clock);
  EXPECT_EQ(dut.Run("SendStaticPassAccept"), std::vector<std::string>{"StaticPassAcceptFailed"});
  EXPECT_EQ(dut.Run("SendConfirm"), std::vector<std::string>{"ConfirmFailed"});
  EXPECT_EQ(dut.Run("SendCommitted"), std::vector<std::string>{"CommittedFailed"});
  EXPECT_EQ(dut.Run("SendDoingPass"), std::vector<std::string>{"DoingPassFailed"});
  ASSERT_EQ(dut.failures.size(), 4u);
  EXPECT_EQ(dut.failures[0], "Test/Behavior:SendStaticPassAccept: no pending request to accept");
  EXPECT_EQ(dut.relay.Take(), (std::vector<std::string>{"StaticPassAcceptFailed", "ConfirmFailed",
                                                        "CommittedFailed", "DoingPassFailed"}));
  // Ending an attempt that does not exist is not a failure.
  EXPECT_EQ(dut.Run("SendStopped"), std::vector<std::string>{"StoppedSent"});
  EXPECT_EQ(dut.failures.size(), 4u);
}

TEST(TeamActionsTest, SynchronismActionsRaiseTheirFlag) {
  wisdom::ManualClock clock;
  Robot dut(2, &clock);
  const std::map<std::string, SyncFlag> flags = {{"SendReady2Receive", SyncFlag::kReady2Receive},
                                                 {"SendFoulTaken", SyncFlag::kFoulTaken},
                                                 {"SendPenaltyTaken", SyncFlag::kPenaltyTaken}};
  for (const auto& [name, flag] : flags) {
    EXPECT_FALSE(dut.world.OwnFlag(flag)) << name;
    EXPECT_EQ(dut.Run(name).size(), 1u) << name;
    EXPECT_TRUE(dut.world.NextWorldInfo().sync.test(flag)) << name;
  }
  // PassDone and DynamicPassEnded belong to an attempt.
  dut.Run("SendLongPassRequest");
  dut.Run("SendPassDone");
  dut.Run("SendDynamicPassEnded");
  EXPECT_TRUE(dut.world.OwnFlag(SyncFlag::kPassDone));
  EXPECT_TRUE(dut.world.OwnFlag(SyncFlag::kDynamicPassEnded));
}

TEST(TeamActionsTest, ChoosesTheAcceptorNearestTheBall) {
  wisdom::ManualClock clock;
  Robot r1(2, &clock), a(3, &clock), b(4, &clock);
  r1.world.mutable_own()->ball.confidence = 1.0;
  r1.world.mutable_own()->ball.position = {2.0, 2.0};
  r1.world.OnWorldInfo(Mate(3, {-3.0, 0.0, 0.0}));
  r1.world.OnWorldInfo(Mate(4, {1.0, 2.5, 0.0}));
  EXPECT_EQ(ChoosePartner(r1.world), -1);
  r1.Run("SendStaticPassRequest");
  for (const CommitmentMessage& m : r1.world.TakeOutgoingCommitmentMessages()) {
    a.world.OnCommitmentMessage(m);
    b.world.OnCommitmentMessage(m);
  }
  ASSERT_TRUE(a.world.commitment().NewestPendingRequest(clock.Now()).has_value());
  a.world.mutable_commitment()->SendAccept(clock.Now());
  b.world.mutable_commitment()->SendAccept(clock.Now());
  Deliver(&a, &r1);
  Deliver(&b, &r1);
  EXPECT_EQ(ChoosePartner(r1.world), 4);
  r1.world.mutable_own()->ball.confidence = 0.0;  // nobody knows the ball: the first acceptor
  EXPECT_EQ(ChoosePartner(r1.world), 3);
}

// A static pass of three robots: SendConfirm confirms static_pass_receivers
// acceptors, nearest the ball first; PassToFallbackReceiver turns the pass to
// the second and fails without one.
TEST(TeamActionsTest, ConfirmsTwoReceiversAndTurnsThePassToTheSecond) {
  wisdom::ManualClock clock;
  Robot r1(2, &clock, 2), a(3, &clock), b(4, &clock), c(5, &clock);
  r1.world.mutable_own()->ball.confidence = 1.0;
  r1.world.mutable_own()->ball.position = {2.0, 2.0};
  r1.world.OnWorldInfo(Mate(3, {-3.0, 0.0, 0.0}));
  r1.world.OnWorldInfo(Mate(4, {1.0, 2.5, 0.0}));
  r1.world.OnWorldInfo(Mate(5, {0.0, 0.0, 0.0}));
  EXPECT_EQ(r1.Run("PassToFallbackReceiver"),
            (std::vector<std::string>{"FallbackReceiverFailed"}));  // no attempt
  r1.Run("SendStaticPassRequest");
  for (const CommitmentMessage& m : r1.world.TakeOutgoingCommitmentMessages()) {
    for (Robot* r : {&a, &b, &c}) r->world.OnCommitmentMessage(m);
  }
  for (Robot* r : {&a, &b, &c}) {
    r->world.mutable_commitment()->SendAccept(clock.Now());
    Deliver(r, &r1);
  }
  EXPECT_EQ(ChoosePartners(r1.world, 2), (std::vector<int>{4, 5}));
  EXPECT_EQ(ChoosePartners(r1.world, 5), (std::vector<int>{4, 5, 3}));

  EXPECT_EQ(r1.Run("SendConfirm"), (std::vector<std::string>{"ConfirmSent"}));
  EXPECT_EQ(r1.world.commitment().partners(), (std::vector<int>{4, 5}));
  int confirms = 0, rejects = 0;
  for (const CommitmentMessage& m : r1.world.TakeOutgoingCommitmentMessages()) {
    confirms += m.kind == wisdom::CommitmentKind::kConfirm;
    if (m.kind == wisdom::CommitmentKind::kReject) {
      ++rejects;
      EXPECT_EQ(m.addressee, 3);
    }
  }
  EXPECT_EQ(confirms, 2);
  EXPECT_EQ(rejects, 1);
  EXPECT_EQ(r1.Run("PassToFallbackReceiver"), (std::vector<std::string>{"FallbackReceiverChosen"}));
  EXPECT_EQ(r1.world.commitment().partner(), 5);
  EXPECT_EQ(r1.world.commitment().fallback(), 4);
}

TEST(EventRelayTest, KeepsEachEventOnceInOrder) {
  EventRelay dut;
  dut.Raise("B");
  dut.Raise("A");
  dut.Raise("B");
  EXPECT_EQ(dut.Take(), (std::vector<std::string>{"B", "A"}));
  EXPECT_TRUE(dut.Take().empty());
}

}  // namespace
}  // namespace petrel::robot
