#pragma once
/// @file
/// The role decision of the TeamOrganizer's predicates (thesis 3.2.1): the
/// ball ranking (ClosestToBall, SecondClosestToBall), the goal ranking
/// (AmIDefender), the role they give, and the fixing of that decision during
/// set pieces and passes.

#include <cstdint>
#include <limits>
#include <map>
#include <string_view>

namespace petrel::wisdom {

class WorldModel;
struct PredicateMemory;

/// The roles of TacticBase (thesis 3.2.1). kNone is the goalkeeper's, which the
/// thesis keeps out of the roles.
enum class Role : std::uint8_t { kNone, kAttacker, kDefender, kSupporter };
/// The role net's name, e.g. "RoleAttacker"; "None" for kNone.
const char* RoleName(Role role);
/// The role whose net is named @p net_name ("RoleAttacker", ...); kNone for
/// any other name (RoleKeeper, or "" while no role runs).
Role RoleOfNet(std::string_view net_name);

/// One evaluation of the role predicates.
struct RoleDecision {
  Role role = Role::kDefender;  ///< thesis: a robot starts as Defender
  bool closest_to_ball = false;
  bool second_closest_to_ball = false;
  /// Rank of the robot's distance to our goal among the field robots (0 =
  /// closest); -1 for the goalkeeper.
  int goal_rank = -1;

  friend bool operator==(const RoleDecision& a, const RoleDecision& b) {
    return a.role == b.role && a.closest_to_ball == b.closest_to_ball &&
           a.second_closest_to_ball == b.second_closest_to_ball && a.goal_rank == b.goal_rank;
  }
  friend bool operator!=(const RoleDecision& a, const RoleDecision& b) { return !(a == b); }
};

/// How well a robot knows the ball, for the ranking: robots that see the ball
/// themselves come first, then robots that only know it from a teammate, then
/// robots that know nothing (not ranked).
enum class BallTier : std::uint8_t { kOwn = 0, kTeam = 1, kUnknown = 2 };

/// This robot's place in the ball ranking.
struct BallRank {
  BallTier tier = BallTier::kUnknown;
  double distance = std::numeric_limits<double>::infinity();  ///< [m] to the ranking's ball
  int rank = 0;  ///< field robots ahead of this one (0 = closest)
};

/// The ball ranking among the field robots (this one and the active teammates,
/// goalkeepers excluded), with the pairwise margin of
/// PredicateThresholds::ball_rank_margin. Every robot's distance is to where
/// the same ball will be ball_rank_lead later (not led when held): this robot's
/// own estimate if it has one, else the team's ball; the teammates' published
/// estimates only place them in their tier (they are older than ours, and a
/// ball that just started rolling would rank us first in every robot's view).
/// @param[in,out] memory the pairwise order.
BallRank RankByBall(const WorldModel& world, PredicateMemory* memory);
/// The rank of this robot's distance to our goal among the field robots, with
/// the margin PredicateThresholds::goal_rank_margin. -1 for the goalkeeper.
int RankByGoalDistance(const WorldModel& world, PredicateMemory* memory);

/// The role predicates as they are now (thesis 3.2.1): Attacker if closest to
/// the ball (and seeing it), Defender if among the num_defenders robots
/// closest to our goal and neither closest nor second closest to the ball,
/// Supporter otherwise; the goalkeeper gets kNone. A team of at most
/// num_defenders field robots keeps one of them out of defence (the one
/// farthest from our goal): only an attacker or a supporter looks for and
/// goes to a ball nobody sees, and with every field robot defending nobody
/// would. Computed once per PredicateMemory::evaluation when that is set.
RoleDecision EvaluateRoles(const WorldModel& world, PredicateMemory* memory);

/// Whether roles are fixed now: during a set piece (FoulSituation or
/// DroppedBall) and while this robot is in a commitment attempt (static or
/// dynamic pass). A defender is in no dynamic-pass commitment, so its role is
/// fixed only during set pieces, as the thesis asks.
bool RolesFixedNow(const WorldModel& world, PredicateMemory* memory);

/// The role decision the role predicates use (thesis 3.2.1): EvaluateRoles()
/// while roles are not fixed; once fixing starts, the decision of the last
/// evaluation before it began (the robot entered the pass or set piece in that
/// role; predicates are evaluated every tick, and one older than 1 s is
/// replaced by a fresh evaluation), held until fixing ends. When the ball is found ("a new
/// evaluation is made and fixed"), the decision is made again: by a robot that did not see the
/// ball when it was fixed, once it sees it, and by every robot of a team none of whose robots
/// knew the ball then, once the team knows it (a searcher found it: the others take their places
/// around it, the second closest receives); not once a commitment started. A new set piece
/// without a STOP between re-fixes too.
const RoleDecision& FixedRoles(const WorldModel& world, PredicateMemory* memory);

}  // namespace petrel::wisdom
