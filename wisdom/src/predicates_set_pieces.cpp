#include "petrel/wisdom/predicates_set_pieces.h"

#include <algorithm>

#include "petrel/wisdom/predicates_commitment.h"
#include "petrel/wisdom/roles.h"
#include "predicate_helpers.h"

namespace petrel::wisdom::predicates {

namespace {

// A set piece (not the dropped ball) is announced or being taken.
bool SetPieceOpen(const WorldModel& world) {
  const SetPieceType t = world.referee().set_piece();
  return t != SetPieceType::kNone && t != SetPieceType::kDroppedBall;
}

bool Is(const WorldModel& world, PredicateMemory* memory, SetPieceType type, Side side) {
  return world.referee().set_piece() == type && world.referee().set_piece_side() == side &&
         FoulSituation(world, memory);
}

}  // namespace

//---- the referee state ---------------------------------------------------------

bool GameIsStarted(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.referee().play_state() == PlayState::kStarted;
}

bool GameIsStopped(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.referee().play_state() == PlayState::kStopped;
}

bool GameIsParked(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.referee().parked();
}

bool GameIsOver(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.referee().phase() == MatchPhase::kGameOver;
}

bool HalfTime(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.referee().phase() == MatchPhase::kHalfTime;
}

bool DroppedBall(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.referee().set_piece() == SetPieceType::kDroppedBall;
}

bool LastWasDroppedBall(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.referee().last_was_dropped_ball();
}

//---- one predicate per set-piece type and side ------------------------------------

bool OurKickOff(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kKickOff, Side::kOurs);
}
bool OppKickOff(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kKickOff, Side::kTheirs);
}
bool OurFreeKick(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kFreeKick, Side::kOurs);
}
bool OppFreeKick(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kFreeKick, Side::kTheirs);
}
bool OurGoalKick(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kGoalKick, Side::kOurs);
}
bool OppGoalKick(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kGoalKick, Side::kTheirs);
}
bool OurThrowIn(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kThrowIn, Side::kOurs);
}
bool OppThrowIn(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kThrowIn, Side::kTheirs);
}
bool OurCornerKick(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kCorner, Side::kOurs);
}
bool OppCornerKick(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kCorner, Side::kTheirs);
}
bool OurPenalty(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kPenalty, Side::kOurs);
}
bool OppPenalty(const WorldModel& w, PredicateMemory* m) {
  return Is(w, m, SetPieceType::kPenalty, Side::kTheirs);
}

bool OurFoul(const WorldModel& world, PredicateMemory* memory) {
  return world.referee().set_piece_side() == Side::kOurs && FoulSituation(world, memory);
}

bool OppFoul(const WorldModel& world, PredicateMemory* memory) {
  return world.referee().set_piece_side() == Side::kTheirs && FoulSituation(world, memory);
}

bool FoulSituation(const WorldModel& world, PredicateMemory* memory) {
  return SetPieceOpen(world) && !FoulSituationEnded(world, memory);
}

//---- the end of a set piece ---------------------------------------------------------

bool OurFoulTaken(const WorldModel& world, PredicateMemory* /*memory*/) {
  const RefereeState& ref = world.referee();
  if (!SetPieceOpen(world) || ref.set_piece_side() != Side::kOurs) return false;
  if (world.foul_taken_noted()) return true;
  return ref.set_piece() == SetPieceType::kPenalty && world.penalty_taken_noted();
}

bool OppFoulTaken(const WorldModel& world, PredicateMemory* memory) {
  const RefereeState& ref = world.referee();
  BallMovedLatch& latch = memory->opp_foul_taken;
  if (latch.episode != ref.episode()) {
    latch = BallMovedLatch{};
    latch.episode = ref.episode();
  }
  if (!SetPieceOpen(world) || ref.set_piece_side() != Side::kTheirs || !ref.set_piece_started()) {
    return false;
  }
  if (latch.latched) return true;
  const auto ball = world.BallOfTeam();
  if (!latch.reference) {
    // Where the ball lay at START; if nobody knew then, where it is first seen.
    if (world.set_piece_ball()) {
      latch.reference = world.set_piece_ball();
    } else if (ball) {
      latch.reference = ball->position;
    }
  }
  if (!latch.reference || !ball) return false;
  const PredicateThresholds& t = world.thresholds();
  const bool moved = Distance(ball->position, *latch.reference) > t.ball_moved_distance;
  if (!moved) {
    latch.moving = false;
    return false;
  }
  if (!latch.moving) {
    latch.moving = true;
    latch.moving_since = world.now();
  }
  latch.latched = world.now() - latch.moving_since >= t.ball_moved_time;
  return latch.latched;
}

bool FoulTimeExpiring(const WorldModel& world, PredicateMemory* /*memory*/) {
  return SetPieceOpen(world) &&
         world.referee().SetPieceTimeExpired(world.now(), world.thresholds().foul_time_margin);
}

bool FoulSituationEnded(const WorldModel& world, PredicateMemory* memory) {
  // All three are evaluated so the OppFoulTaken latch sees every tick.
  const bool ours = OurFoulTaken(world, memory);
  const bool theirs = OppFoulTaken(world, memory);
  const bool expiring = FoulTimeExpiring(world, memory);
  return ours || theirs || expiring;
}

bool PenaltyTaken(const WorldModel& world, PredicateMemory* /*memory*/) {
  const RefereeState& ref = world.referee();
  return ref.set_piece() == SetPieceType::kPenalty && ref.set_piece_side() == Side::kOurs &&
         world.penalty_taken_noted();
}

//---- who does what --------------------------------------------------------------------

bool ShouldITakeFoul(const WorldModel& world, PredicateMemory* memory) {
  return OurFoul(world, memory) && FixedRoles(world, memory).role == Role::kAttacker;
}

bool ShouldIReceiveFoul(const WorldModel& world, PredicateMemory* memory) {
  if (!OurFoul(world, memory)) return false;
  const RoleDecision& d = FixedRoles(world, memory);
  return (d.role == Role::kSupporter && d.second_closest_to_ball) ||
         IAmFallbackReceiver(world, memory);
}

bool IAmFallbackReceiver(const WorldModel& world, PredicateMemory* memory) {
  // Once confirmed, the taker said: the roles may change meanwhile (a ball
  // found re-ranks them), and two receivers must not pick one place.
  const Commitment& c = world.commitment();
  if (c.role() == CommitmentRole::kAccepter && c.behavior() == RelationalBehavior::kStaticPass &&
      c.confirm_received()) {
    return c.confirm_rank() >= 1;
  }
  // Only with the ball known: before, this defender may have to search it
  // (ShouldIFindFoulPosition), as the receiver is ranked to a known ball.
  if (world.config().static_pass_receivers < 2 || world.IsGoalkeeper(world.robot()) ||
      !world.BallOfTeam()) {
    return false;
  }
  const RoleDecision& d = FixedRoles(world, memory);
  return d.role == Role::kDefender && d.goal_rank != 0;
}

bool ShouldIFindFoulPosition(const WorldModel& world, PredicateMemory* memory) {
  // Free kicks, throw-ins and our penalty too, beyond 3.2.2 (docs/nets.md,
  // FindFoulPosition): a set piece of ours nobody sees has no taker.
  const bool searched = DroppedBall(world, memory) || OurKickOff(world, memory) ||
                        OurCornerKick(world, memory) || OppCornerKick(world, memory) ||
                        OurGoalKick(world, memory) || OurFreeKick(world, memory) ||
                        OppFreeKick(world, memory) || OurThrowIn(world, memory) ||
                        OppThrowIn(world, memory) || OurPenalty(world, memory);
  if (!searched || world.BallOfTeam() || world.IsGoalkeeper(world.robot())) return false;
  const RoleDecision& d = FixedRoles(world, memory);
  if (d.role == Role::kSupporter) return true;
  return d.role == Role::kDefender && d.goal_rank != 0;
}

bool Ready2ReceiveFoul(const WorldModel& world, PredicateMemory* /*memory*/) {
  if (world.commitment().active()) return internal::PartnerFlag(world, SyncFlag::kReady2Receive);
  for (const auto& [robot, record] : world.teammates()) {
    if (world.IsFresh(record) &&
        WorldModel::TeammateFlagRaisedSince(record, SyncFlag::kReady2Receive,
                                            world.referee().episode_start())) {
      return true;
    }
  }
  return false;
}

namespace {

// The lane of a static pass from the team's ball to where @p receiver catches
// it (foul_catch_distance in front of it: an opponent behind the receiver
// does not block the pass).
bool StaticPassLaneClear(const WorldModel& world, const TeammateRecord* receiver) {
  const auto ball = world.BallOfTeam();
  if (receiver == nullptr || !ball) return false;
  const Vec2 at = receiver->info.pose.position();
  const Vec2 to_ball = ball->position - at;
  const double d = to_ball.norm();
  const double catch_at = std::min(d, world.thresholds().foul_catch_distance);
  const Vec2 end = d > 0.0 ? at + (catch_at / d) * to_ball : at;
  return internal::SegmentClear(world, ball->position, end);
}

}  // namespace

bool FoulPassLaneClear(const WorldModel& world, PredicateMemory* /*memory*/) {
  return StaticPassLaneClear(world, world.Partner());
}

bool FallbackPassLaneClear(const WorldModel& world, PredicateMemory* /*memory*/) {
  const Commitment& c = world.commitment();
  const int fallback = c.fallback();
  if (fallback < 0) return false;
  const TeammateRecord* record = world.FreshTeammate(fallback);
  if (record == nullptr ||
      !WorldModel::TeammateFlagRaisedSince(*record, SyncFlag::kReady2Receive, c.attempt_start())) {
    return false;
  }
  return StaticPassLaneClear(world, record);
}

bool StopFoulCommitment(const WorldModel& world, PredicateMemory* memory) {
  return GameIsStopped(world, memory) || FoulTimeExpiring(world, memory) ||
         internal::RefereeChangedSinceAttempt(world) || NotCommittedPartner(world, memory) ||
         PartnerStoppedCommitment(world, memory);
}

}  // namespace petrel::wisdom::predicates
