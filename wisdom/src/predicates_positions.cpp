#include "petrel/wisdom/predicates_positions.h"

#include <algorithm>

#include "petrel/wisdom/hysteresis.h"
#include "petrel/wisdom/positions.h"
#include "petrel/wisdom/roles.h"
#include "predicate_helpers.h"

namespace petrel::wisdom::predicates {

using internal::AtPosture;

bool IsAtDribblePosition(const WorldModel& world, PredicateMemory* memory) {
  return AtPosture(world, DribblePosition(world), true, &memory->dribble_position);
}

bool IsAtTakeFoulPosition(const WorldModel& world, PredicateMemory* memory) {
  return AtPosture(world, TakeFoulPosition(world), true, &memory->take_foul_position);
}

bool IsAtReceiveFoulPosition(const WorldModel& world, PredicateMemory* memory) {
  return AtPosture(world, OwnReceiveFoulPosition(world, memory), true,
                   &memory->receive_foul_position);
}

bool IsAtStartPosition(const WorldModel& world, PredicateMemory* memory) {
  return AtPosture(world, StartPosition(world), false, &memory->start_position);
}

bool IsAtDefenderPosition(const WorldModel& world, PredicateMemory* memory) {
  const int rank = FixedRoles(world, memory).goal_rank;
  return AtPosture(world, DefenderPosition(world, rank < 0 ? 0 : rank), false,
                   &memory->defender_position);
}

bool IsAtMidfield(const WorldModel& world, PredicateMemory* memory) {
  return AtPosture(world, MidfieldPosition(world), false, &memory->midfield);
}

bool IsAtOppPenaltyArea(const WorldModel& world, PredicateMemory* memory) {
  const PredicateThresholds& t = world.thresholds();
  bool& s = memory->at_opp_penalty_area;
  s = world.field().InOpponentPenaltyArea(world.own().pose.position(),
                                          s ? t.area_margin_off : t.area_margin_on);
  return s;
}

bool IsAtOwnPenaltyArea(const WorldModel& world, PredicateMemory* memory) {
  const PredicateThresholds& t = world.thresholds();
  bool& s = memory->at_own_penalty_area;
  s = world.field().InOwnPenaltyArea(world.own().pose.position(),
                                     s ? t.area_margin_off : t.area_margin_on);
  return s;
}

namespace {
bool AtCorner(const WorldModel& world, PredicateMemory* memory, Corner corner) {
  return AtPosture(world, CornerSearchPosition(world, corner), false,
                   &memory->corners[static_cast<std::size_t>(corner)]);
}
}  // namespace

bool IsAtOppLeftCorner(const WorldModel& w, PredicateMemory* m) {
  return AtCorner(w, m, Corner::kOppLeft);
}
bool IsAtOppRightCorner(const WorldModel& w, PredicateMemory* m) {
  return AtCorner(w, m, Corner::kOppRight);
}
bool IsAtOwnLeftCorner(const WorldModel& w, PredicateMemory* m) {
  return AtCorner(w, m, Corner::kOwnLeft);
}
bool IsAtOwnRightCorner(const WorldModel& w, PredicateMemory* m) {
  return AtCorner(w, m, Corner::kOwnRight);
}

bool IsAtDynamicPassReceivePosition(const WorldModel& world, PredicateMemory* memory) {
  return AtPosture(world, DynamicPassReceivePosition(world), true,
                   &memory->dynamic_pass_receive_position);
}

bool IsTurnedToOppGoal(const WorldModel& world, PredicateMemory* memory) {
  const auto ball = world.BallOfTeam();
  if (!ball) {
    memory->turned_to_opp_goal = false;
    return false;
  }
  const Pose2D& me = world.own().pose;
  double error = AngleBetween(me.theta, Heading(world.field().opponent_goal() - me.position()));
  if (!world.own().has_ball) {
    error = std::max(error, AngleBetween(me.theta, Heading(ball->position - me.position())));
  }
  const PredicateThresholds& t = world.thresholds();
  return BelowWithHysteresis(error, t.heading_tolerance_on, t.heading_tolerance_off,
                             &memory->turned_to_opp_goal);
}

}  // namespace petrel::wisdom::predicates
