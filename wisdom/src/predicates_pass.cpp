#include "petrel/wisdom/predicates_pass.h"

#include <algorithm>
#include <limits>

#include "petrel/wisdom/hysteresis.h"
#include "petrel/wisdom/predicates_ball.h"
#include "petrel/wisdom/predicates_commitment.h"
#include "petrel/wisdom/predicates_set_pieces.h"
#include "petrel/wisdom/roles.h"
#include "predicate_helpers.h"

namespace petrel::wisdom::predicates {

namespace {

const std::vector<RelationalBehavior>& DynamicPasses() {
  static const std::vector<RelationalBehavior> kPasses = {RelationalBehavior::kShortPass,
                                                          RelationalBehavior::kLongPass};
  return kPasses;
}

// The pending dynamic-pass request this robot could answer, if any.
std::optional<PendingRequest> PendingDynamicRequest(const WorldModel& world) {
  if (world.commitment().active()) return std::nullopt;
  return world.commitment().NewestPendingRequest(world.now(), DynamicPasses());
}

}  // namespace

bool DynamicPassRequest(const WorldModel& world, PredicateMemory* /*memory*/) {
  return PendingDynamicRequest(world).has_value();
}

bool ShortPassConditionsOK(const WorldModel& world, PredicateMemory* memory) {
  const bool has_ball = HeldBallFor(world, memory, world.thresholds().short_pass_hold);
  return GameIsStarted(world, memory) && LastWasDroppedBall(world, memory) &&
         !world.short_pass_done() && has_ball;
}

bool LongPassConditionsOK(const WorldModel& world, PredicateMemory* memory) {
  const bool has_ball = HasBall(world, memory);
  const PredicateThresholds& t = world.thresholds();
  if (!WeWantLongPass(world, memory) || !GameIsStarted(world, memory) || has_ball) {
    memory->long_pass_ok = false;
    return false;
  }
  bool geometry = false;
  if (const TeammateRecord* attacker = internal::TeammateWithBall(world)) {
    const Vec2 me = world.own().pose.position();
    const Vec2 them = attacker->info.pose.position();
    const double d = Distance(me, them);
    geometry = d >= t.long_pass_min_distance && d <= t.long_pass_max_distance &&
               internal::SegmentClear(world, them, me) &&
               internal::SegmentClear(world, me, world.field().opponent_goal());
  }
  return HoldTrue(geometry, world.now(), t.long_pass_release, &memory->long_pass_ok_last_true,
                  &memory->long_pass_ok);
}

bool DynamicPassConditionsOK(const WorldModel& world, PredicateMemory* memory) {
  switch (FixedRoles(world, memory).role) {
    case Role::kAttacker: return ShortPassConditionsOK(world, memory);
    case Role::kSupporter: return LongPassConditionsOK(world, memory);
    default: return false;
  }
}

bool ShortPassMoreLikely(const WorldModel& world, PredicateMemory* memory) {
  const Vec2 me = world.own().pose.position();
  std::optional<std::pair<int, Vec2>> receiver;
  double nearest = std::numeric_limits<double>::infinity();
  // Evaluated every tick the Attacker may pass: no ActiveTeammates() vector.
  for (const auto& [robot, mate] : world.teammates()) {
    if (!world.IsActive(mate) || world.IsGoalkeeper(robot)) continue;
    const Vec2 at = mate.info.pose.position();
    const double d = Distance(me, at);
    if (d < nearest) {
      nearest = d;
      receiver = std::make_pair(mate.info.robot, at);
    }
  }
  const WorldModelConfig& config = world.config();
  memory->pass_outlook = ChoosePass(config.pass_choice_table.get(), config.pass_choice,
                                    world.field(), me, receiver, world.now());
  return memory->pass_outlook.choice == RelationalBehavior::kShortPass;
}

bool DynamicPassAcceptConditionsOK(const WorldModel& world, PredicateMemory* memory) {
  const auto request = PendingDynamicRequest(world);
  if (!request) return false;
  const bool has_ball = HasBall(world, memory);
  const TeammateRecord* holder = internal::TeammateWithBall(world);
  const bool from_taker = holder != nullptr && holder->info.robot == request->message.sender;
  if (request->message.behavior == RelationalBehavior::kShortPass || from_taker) {
    return !has_ball && EvaluateRoles(world, memory).second_closest_to_ball;
  }
  if (!has_ball) return false;
  // Long pass: accept when the way to the goal is blocked within range.
  const PredicateThresholds& t = world.thresholds();
  const Vec2 me = world.own().pose.position();
  const Vec2 goal = world.field().opponent_goal();
  const double d = Distance(me, goal);
  const Vec2 end = me + (std::min(d, t.goal_blocked_range) / std::max(d, 1e-9)) * (goal - me);
  return !internal::SegmentClear(world, me, end);
}

bool DoingShortPass(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.commitment().active() &&
         internal::OwnOrPartnerFlag(world, SyncFlag::kDoingShortPass);
}

bool DoingLongPass(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.commitment().active() && internal::OwnOrPartnerFlag(world, SyncFlag::kDoingLongPass);
}

bool PartnerReady2Receive(const WorldModel& world, PredicateMemory* /*memory*/) {
  return internal::PartnerFlag(world, SyncFlag::kReady2Receive);
}

bool PassDone(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.commitment().active() && internal::OwnOrPartnerFlag(world, SyncFlag::kPassDone);
}

bool IsTurnedToPartner(const WorldModel& world, PredicateMemory* memory) {
  const TeammateRecord* partner = world.Partner();
  if (partner == nullptr) {
    memory->turned_to_partner = false;
    return false;
  }
  const Pose2D& me = world.own().pose;
  const double bearing = Heading(partner->info.pose.position() - me.position());
  const PredicateThresholds& t = world.thresholds();
  return BelowWithHysteresis(AngleBetween(me.theta, bearing), t.heading_tolerance_on,
                             t.heading_tolerance_off, &memory->turned_to_partner);
}

bool DynamicPassEnded(const WorldModel& world, PredicateMemory* /*memory*/) {
  return world.commitment().active() &&
         internal::OwnOrPartnerFlag(world, SyncFlag::kDynamicPassEnded);
}

bool DynamicPassTimeOver(const WorldModel& world, PredicateMemory* /*memory*/) {
  const Commitment& c = world.commitment();
  return c.committed() && world.now() - c.committed_since() >= world.thresholds().dynamic_pass_time;
}

bool OpponentHasBall(const WorldModel& world, PredicateMemory* memory) {
  const auto ball = world.BallOfTeam();
  if (!ball || BallInOurPossession(world, memory)) {
    memory->opponent_at_ball = false;
    return false;
  }
  double nearest = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : internal::OpponentObstacles(world)) {
    nearest = std::min(nearest, Distance(o.position, ball->position));
  }
  const PredicateThresholds& t = world.thresholds();
  const bool at_ball = BelowWithHysteresis(nearest, t.opponent_at_ball_on, t.opponent_at_ball_off,
                                           &memory->opponent_at_ball);
  if (!at_ball || ball->velocity.norm() > t.opponent_ball_max_speed) return false;
  double ours = Distance(world.own().pose.position(), ball->position);
  for (const TeammateRecord* r : world.ActiveTeammates()) {
    ours = std::min(ours, Distance(r->info.pose.position(), ball->position));
  }
  return nearest < ours;
}

bool StopDynamicPass(const WorldModel& world, PredicateMemory* memory) {
  if (!world.commitment().active()) return true;
  return GameIsStopped(world, memory) || FoulSituation(world, memory) ||
         DroppedBall(world, memory) || internal::RefereeChangedSinceAttempt(world) ||
         DynamicPassTimeOver(world, memory) || NotCommittedPartner(world, memory) ||
         PartnerStoppedCommitment(world, memory) ||
         (!PassDone(world, memory) && !world.BallOfTeam().has_value()) ||
         OpponentHasBall(world, memory);
}

}  // namespace petrel::wisdom::predicates
