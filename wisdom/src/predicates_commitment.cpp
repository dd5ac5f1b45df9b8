#include "petrel/wisdom/predicates_commitment.h"

#include "petrel/wisdom/predicates_pass.h"
#include "petrel/wisdom/predicates_roles.h"
#include "petrel/wisdom/predicates_set_pieces.h"

namespace petrel::wisdom::predicates {

namespace {
Duration SinceLastStep(const WorldModel& world) {
  return world.now() - world.commitment().last_step_time();
}
}  // namespace

bool RequestReceived(const WorldModel& world, PredicateMemory* /*memory*/) {
  return !world.commitment().active() &&
         world.commitment().NewestPendingRequest(world.now()).has_value();
}

bool StaticPassRequest(const WorldModel& world, PredicateMemory* /*memory*/) {
  return !world.commitment().active() &&
         world.commitment()
             .NewestPendingRequest(world.now(), {RelationalBehavior::kStaticPass})
             .has_value();
}

bool AcceptReceived(const WorldModel& world, PredicateMemory* /*memory*/) {
  const Commitment& c = world.commitment();
  return c.phase() == CommitmentPhase::kRequesting && !c.acceptors().empty();
}

bool AcceptsCollected(const WorldModel& world, PredicateMemory* memory) {
  if (!AcceptReceived(world, memory)) return false;
  const Commitment& c = world.commitment();
  switch (c.behavior()) {
    case RelationalBehavior::kShortPass:
    case RelationalBehavior::kLongPass:
      return world.now() - c.first_accept_time() >= c.timers().dynamic_pass_accept_window;
    case RelationalBehavior::kStaticPass:
    case RelationalBehavior::kCustom: break;
  }
  return true;
}

bool ConfirmReceived(const WorldModel& world, PredicateMemory* /*memory*/) {
  const Commitment& c = world.commitment();
  return c.role() == CommitmentRole::kAccepter && c.confirm_received();
}

bool RejectReceived(const WorldModel& world, PredicateMemory* /*memory*/) {
  const Commitment& c = world.commitment();
  return c.role() == CommitmentRole::kAccepter && c.reject_received();
}

bool CommittedReceived(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.commitment().active() && world.commitment().partner_committed();
}

bool RequestTimeExpired(const WorldModel& world, PredicateMemory* memory) {
  const Commitment& c = world.commitment();
  if (c.phase() != CommitmentPhase::kRequesting) return false;
  switch (c.behavior()) {
    case RelationalBehavior::kShortPass:
    case RelationalBehavior::kLongPass: return false;
    case RelationalBehavior::kStaticPass:
      return SinceLastStep(world) >= c.timers().static_pass_request_wait ||
             OnlyRobotRunning(world, memory) || GameIsStarted(world, memory);
    case RelationalBehavior::kCustom: break;
  }
  return SinceLastStep(world) >= c.timers().request_wait;
}

bool ConfirmTimeExpired(const WorldModel& world, PredicateMemory* /*memory*/) {
  const Commitment& c = world.commitment();
  return c.phase() == CommitmentPhase::kAccepted && world.now() >= c.ConfirmDeadline();
}

bool CommittedTimeExpired(const WorldModel& world, PredicateMemory* /*memory*/) {
  const Commitment& c = world.commitment();
  return c.phase() == CommitmentPhase::kAwaitingCommitted &&
         SinceLastStep(world) >= c.timers().committed_wait;
}

bool CommittedPartner(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.commitment().committed();
}

bool NotCommittedPartner(const WorldModel& world, PredicateMemory* /*memory*/) {
  const Commitment& c = world.commitment();
  if (!c.active()) return false;
  if (c.partner_stopped()) return true;
  if (!c.committed()) return false;
  // Every partner (R1 of a static pass of three robots has two).
  for (int robot : c.partners()) {
    const TeammateRecord* partner = world.FreshTeammate(robot);
    if (partner == nullptr || !partner->info.running) return true;
    // The partner's flag lags our commitment by its publishing period; only a
    // sample received well after we committed, still without it, means the
    // partner dropped out (its STOPPED was lost).
    if (!partner->info.sync.test(SyncFlag::kCommitted) &&
        partner->received >= c.committed_since() + c.timers().committed_wait) {
      return true;
    }
  }
  return false;
}

bool EndCommitmentMe(const WorldModel& world, PredicateMemory* memory) {
  const Commitment& c = world.commitment();
  if (!c.committed() && !c.partner_stopped()) return false;
  switch (c.behavior()) {
    case RelationalBehavior::kStaticPass:
      return OurFoulTaken(world, memory) || StopFoulCommitment(world, memory);
    case RelationalBehavior::kShortPass:
    case RelationalBehavior::kLongPass:
      return DynamicPassEnded(world, memory) || StopDynamicPass(world, memory);
    case RelationalBehavior::kCustom: break;
  }
  return c.partner_stopped();
}

bool PartnerStoppedCommitment(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.commitment().active() && world.commitment().partner_stopped();
}

}  // namespace petrel::wisdom::predicates
