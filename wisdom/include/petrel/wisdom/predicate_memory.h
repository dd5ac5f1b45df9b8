#pragma once
/// @file
/// PredicateMemory: the per-robot state of the predicates (hysteresis bands,
/// pairwise ranking order, the fixed role, latches). One instance per robot,
/// passed to every predicate with that robot's WorldModel. Plain data; a fresh
/// (default) memory means "no history".

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/pass_choice.h"
#include "petrel/wisdom/roles.h"

namespace petrel::wisdom {

/// Hysteresis of "the robot is at a posture": position and heading separately.
struct PostureHysteresis {
  bool position = false;
  bool heading = false;
};

/// The fixed role decision (thesis 3.2.1).
struct RoleLock {
  bool active = false;
  RoleDecision decision;
  bool without_ball = false;       ///< fixed while this robot did not see the ball
  bool team_without_ball = false;  ///< ... and nobody in the team knew it
  std::uint64_t episode = 0;       ///< referee episode the decision was fixed in
  bool alone = false;              ///< fixed without a recent live evaluation (just joined)
  bool has_live = false;           ///< decision holds a live evaluation...
  Time live_time{0};               ///< ...made at this time
};

/// "The ball moved since the set piece started" (OppFoulTaken), latched per episode.
struct BallMovedLatch {
  std::uint64_t episode = std::numeric_limits<std::uint64_t>::max();
  std::optional<Vec2> reference;  ///< the ball where it lay when the set piece started
  bool moving = false;            ///< beyond the distance now
  Time moving_since{0};
  bool latched = false;
};

/// Everything the predicates remember between evaluations, for one robot.
struct PredicateMemory {
  /// A caller that evaluates many predicates on a world that does not change
  /// meanwhile (a robot's control tick) sets a new non-zero number each time;
  /// what several predicates share (the role evaluation) is then computed once
  /// per number. 0 (the default): computed at every call.
  std::uint64_t evaluation = 0;
  std::uint64_t roles_evaluation = 0;  ///< the number `roles` was computed for
  RoleDecision roles;                  ///< EvaluateRoles() of that evaluation

  //---- ranking and roles ---------------------------------------------------------
  std::map<int, bool> ball_ahead;         ///< teammate -> ahead of this robot in the ball ranking
  std::map<int, Time> both_attack_since;  ///< teammate -> since when it and we publish RoleAttacker
  std::set<int> yielded_to;  ///< teammates this robot yielded the attacker's role to (RankByBall)
  std::map<int, bool> goal_ahead;  ///< teammate -> ahead of this robot in the goal ranking
  RoleLock role_lock;

  //---- the ball ----------------------------------------------------------------
  bool see_ball = false;
  bool has_ball = false;
  Time has_ball_last_true{0};
  bool long_pass_ok = false;  ///< LongPassConditionsOK, held (long_pass_release)
  /// ShortPassMoreLikely's last choice and what it was made from (the robot
  /// publishes it: WorldInfo::pass_outlook).
  PassOutlook pass_outlook;
  Time long_pass_ok_last_true{0};
  bool has_ball_raw = false;  ///< own().has_ball at the last HasBall evaluation
  Time has_ball_since{0};     ///< ... true since then
  bool close_to_ball = false;
  bool opponent_at_ball = false;
  bool ball_in_opp_goal_area = false;
  bool ball_close_to_own_goal = false;
  bool ball_shot_at_own_goal = false;
  bool shoot_in_range = false;
  bool shoot_aimed = false;
  bool near_opp_goal = false;
  BallMovedLatch opp_foul_taken;

  //---- postures ----------------------------------------------------------------
  PostureHysteresis dribble_position;
  PostureHysteresis take_foul_position;
  PostureHysteresis receive_foul_position;
  PostureHysteresis start_position;
  PostureHysteresis defender_position;
  PostureHysteresis midfield;
  PostureHysteresis dynamic_pass_receive_position;
  std::array<PostureHysteresis, 4> corners;  ///< indexed by Corner (positions.h)
  bool turned_to_partner = false;
  bool turned_to_opp_goal = false;
  bool at_opp_penalty_area = false;
  bool at_own_penalty_area = false;
};

}  // namespace petrel::wisdom
