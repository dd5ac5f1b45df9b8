#include "petrel/wisdom/roles.h"

#include <algorithm>
#include <optional>
#include <set>
#include <vector>

#include "petrel/wisdom/hysteresis.h"
#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/predicates_set_pieces.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::wisdom {

const char* RoleName(Role role) {
  switch (role) {
    case Role::kNone: return "None";
    case Role::kAttacker: return "RoleAttacker";
    case Role::kDefender: return "RoleDefender";
    case Role::kSupporter: return "RoleSupporter";
  }
  return "?";
}

Role RoleOfNet(std::string_view net_name) {
  for (Role r : {Role::kAttacker, Role::kDefender, Role::kSupporter}) {
    if (net_name == RoleName(r)) return r;
  }
  return Role::kNone;
}

namespace {

struct Candidate {
  int robot = 0;
  BallTier tier = BallTier::kUnknown;
  double ball_distance = 0.0;
  double goal_distance = 0.0;
  bool attacks = false;  ///< publishes RoleAttacker now
};

bool PublishesAttacker(const WorldInfo& info) {
  return info.role == RoleName(Role::kAttacker);
}

// Longer than a role handover, in which the new attacker publishes its role a
// sample or two before the old one publishes its new one.
constexpr Duration kAttackConflictTime = Seconds(0.5);

// Somebody holds the ball: this robot or an active teammate says so.
bool BallHeld(const WorldModel& world) {
  if (world.own().has_ball) return true;
  for (const TeammateRecord* r : world.ActiveTeammates()) {
    if (r->info.has_ball) return true;
  }
  return false;
}

// Where a ball at @p position rolling at @p velocity will be after the
// ranking's lead time, slowing down by the floor's deceleration. A held ball
// is not rolling: it moves with its holder and is ranked where it is (led,
// the ball of a robot dribbling at a teammate ahead would be that teammate's).
Vec2 BallAhead(const WorldModel& world, const Vec2& position, const Vec2& velocity) {
  const PredicateThresholds& t = world.thresholds();
  if (BallHeld(world)) return position;
  const double speed = velocity.norm();
  const double lead = ToSeconds(t.ball_rank_lead);
  if (speed <= 1e-6 || lead <= 0.0) return position;
  const double a = std::max(t.ball_deceleration, 1e-6);
  const double rolling = std::min(lead, speed / a);
  const double travel = speed * rolling - 0.5 * a * rolling * rolling;
  return position + (travel / speed) * velocity;
}

// The ball every candidate is measured to: this robot's own estimate when it
// knows the ball, else the team ball. One ball for all, so the ranking does not
// compare our fresh estimate with the ones teammates published a tick or more
// ago: when a ball starts rolling every robot would lead its own (moving) ball
// and their (still) ones, find itself nearest and keep that order within the
// margin.
struct RankBall {
  Vec2 position;
  Vec2 velocity;
};
std::optional<RankBall> ReferenceBall(const WorldModel& world,
                                      const std::optional<TeamBall>& team_ball) {
  if (world.OwnKnowsBall()) return RankBall{world.own().ball.position, world.own().ball.velocity};
  if (team_ball) return RankBall{team_ball->position, team_ball->velocity};
  return std::nullopt;
}

// A field robot's place for the rankings: its tier from what it knows of the
// ball (its published estimate; our own state for ourselves), its distance
// from its published pose to where the reference ball will be.
Candidate MakeCandidate(const WorldModel& world, int robot, const Pose2D& pose, bool knows_ball,
                        bool team_knows_ball, const std::optional<RankBall>& ball) {
  Candidate c;
  c.robot = robot;
  c.goal_distance = Distance(pose.position(), world.field().own_goal());
  if (!ball) return c;
  if (knows_ball) {
    c.tier = BallTier::kOwn;
  } else if (team_knows_ball) {
    c.tier = BallTier::kTeam;
  } else {
    return c;
  }
  c.ball_distance = Distance(pose.position(), BallAhead(world, ball->position, ball->velocity));
  return c;
}

int ActiveFieldTeammates(const WorldModel& world) {
  int n = 0;
  for (const TeammateRecord* r : world.ActiveTeammates()) n += !world.IsGoalkeeper(r->info.robot);
  return n;
}

// This robot and the active field teammates (no goalkeepers).
std::vector<Candidate> Others(const WorldModel& world, const std::optional<TeamBall>& team_ball,
                              const std::optional<RankBall>& ball) {
  std::vector<Candidate> out;
  for (const TeammateRecord* r : world.ActiveTeammates()) {
    if (world.IsGoalkeeper(r->info.robot)) continue;
    out.push_back(MakeCandidate(world, r->info.robot, r->info.pose, world.TeammateKnowsBall(*r),
                                team_ball.has_value(), ball));
    out.back().attacks = PublishesAttacker(r->info);
  }
  return out;
}

Candidate Me(const WorldModel& world, const std::optional<TeamBall>& team_ball,
             const std::optional<RankBall>& ball) {
  return MakeCandidate(world, world.robot(), world.own().pose, world.OwnKnowsBall(),
                       team_ball.has_value(), ball);
}

// Forgets the pairwise order of robots that are no longer candidates, so a
// robot coming back is ranked afresh.
template <typename Value>
void Prune(const std::vector<Candidate>& others, std::map<int, Value>* ahead) {
  std::set<int> present;
  for (const Candidate& c : others) present.insert(c.robot);
  for (auto it = ahead->begin(); it != ahead->end();) {
    it = present.count(it->first) ? std::next(it) : ahead->erase(it);
  }
}

}  // namespace

BallRank RankByBall(const WorldModel& world, PredicateMemory* memory) {
  BallRank out;
  if (world.IsGoalkeeper(world.robot())) return out;
  const auto team_ball = world.BallOfTeam();
  const auto ball = ReferenceBall(world, team_ball);
  const Candidate me = Me(world, team_ball, ball);
  const auto others = Others(world, team_ball, ball);
  Prune(others, &memory->ball_ahead);
  Prune(others, &memory->both_attack_since);
  for (auto it = memory->yielded_to.begin(); it != memory->yielded_to.end();) {
    const bool present = std::any_of(others.begin(), others.end(),
                                     [&](const Candidate& c) { return c.robot == *it; });
    it = present ? std::next(it) : memory->yielded_to.erase(it);
  }
  const bool i_attack = PublishesAttacker(world.own());
  out.tier = me.tier;
  if (me.tier != BallTier::kUnknown) out.distance = me.ball_distance;
  for (const Candidate& o : others) {
    // Two robots whose estimates differ (localization above all) can each
    // rank itself ahead of the other, margin or not, and keep it: two
    // attackers for good. Both see the conflict in the roles published; when
    // it outlasts a handover (the new attacker's role out a sample before the
    // old one's) the higher robot number yields and ranks the other ahead for
    // as long as the other publishes RoleAttacker.
    if (o.attacks && i_attack && o.robot < me.robot) {
      const auto [since, fresh] = memory->both_attack_since.emplace(o.robot, world.now());
      if (!fresh && world.now() - since->second >= kAttackConflictTime) {
        memory->yielded_to.insert(o.robot);
      }
    } else {
      memory->both_attack_since.erase(o.robot);
    }
    if (!o.attacks) memory->yielded_to.erase(o.robot);
    bool ahead;
    if (memory->yielded_to.count(o.robot) != 0) {
      ahead = true;
      memory->ball_ahead[o.robot] = true;
    } else if (o.tier != me.tier || me.tier == BallTier::kUnknown) {
      // Tiers order robots outright; the pairwise memory takes the order it
      // gives, so the margin applies from there when the tiers meet again.
      ahead = o.tier < me.tier;
      memory->ball_ahead[o.robot] = ahead;
    } else {
      // A pair without an order yet (a robot started, restarted or came back)
      // takes it from the roles the two publish, so both robots start from
      // the same order: the one attacking is ahead. Compared afresh within
      // the margin, each would find itself nearer by its own estimate.
      if (memory->ball_ahead.count(o.robot) == 0 && o.attacks != i_attack) {
        memory->ball_ahead[o.robot] = o.attacks;
      }
      ahead = AheadWithHysteresis(o.ball_distance, me.ball_distance,
                                  world.thresholds().ball_rank_margin, o.robot, me.robot,
                                  &memory->ball_ahead);
    }
    if (ahead) ++out.rank;
  }
  return out;
}

int RankByGoalDistance(const WorldModel& world, PredicateMemory* memory) {
  if (world.IsGoalkeeper(world.robot())) return -1;
  const Candidate me = Me(world, std::nullopt, std::nullopt);
  const auto others = Others(world, std::nullopt, std::nullopt);
  Prune(others, &memory->goal_ahead);
  int rank = 0;
  for (const Candidate& o : others) {
    if (AheadWithHysteresis(o.goal_distance, me.goal_distance, world.thresholds().goal_rank_margin,
                            o.robot, me.robot, &memory->goal_ahead)) {
      ++rank;
    }
  }
  return rank;
}

namespace {
RoleDecision EvaluateRolesNow(const WorldModel& world, PredicateMemory* memory);
}  // namespace

RoleDecision EvaluateRoles(const WorldModel& world, PredicateMemory* memory) {
  if (memory->evaluation != 0 && memory->roles_evaluation == memory->evaluation) {
    return memory->roles;
  }
  RoleDecision d = EvaluateRolesNow(world, memory);
  memory->roles = d;
  memory->roles_evaluation = memory->evaluation;
  return d;
}

namespace {

RoleDecision EvaluateRolesNow(const WorldModel& world, PredicateMemory* memory) {
  RoleDecision d;
  if (world.IsGoalkeeper(world.robot())) {
    d.role = Role::kNone;
    return d;
  }
  const BallRank ball = RankByBall(world, memory);
  d.goal_rank = RankByGoalDistance(world, memory);
  d.closest_to_ball = ball.tier == BallTier::kOwn && ball.rank == 0;
  d.second_closest_to_ball = ball.tier != BallTier::kUnknown && ball.rank == 1;
  // Every field robot defending would leave a ball nobody sees unsought.
  const int field_robots = 1 + ActiveFieldTeammates(world);
  const int defenders = std::min(world.thresholds().num_defenders, field_robots - 1);
  const bool defender_place = d.goal_rank < defenders;
  if (d.closest_to_ball) {
    d.role = Role::kAttacker;
  } else if (defender_place && !d.second_closest_to_ball) {
    d.role = Role::kDefender;
  } else {
    d.role = Role::kSupporter;
  }
  return d;
}

}  // namespace

bool RolesFixedNow(const WorldModel& world, PredicateMemory* memory) {
  return predicates::FoulSituation(world, memory) || predicates::DroppedBall(world, memory) ||
         world.commitment().active();
}

namespace {

// An active teammate publishes RoleAttacker now.
bool TeammateAttacks(const WorldModel& world) {
  for (const TeammateRecord* r : world.ActiveTeammates()) {
    if (PublishesAttacker(r->info)) return true;
  }
  return false;
}

// A decision this robot takes alone while the team's roles are fixed (it
// joined during a set piece, or found the ball after the fixing) does not take
// the attacker's role from a teammate that holds it: the teammate's role is
// fixed too and would not yield, and two robots would take the set piece. It
// ranks second to the ball behind the attacker instead (so it may receive).
RoleDecision Alone(const WorldModel& world, RoleDecision decision) {
  if (decision.role == Role::kAttacker && TeammateAttacks(world)) {
    decision.role = Role::kSupporter;
    decision.closest_to_ball = false;
    decision.second_closest_to_ball = true;
  }
  return decision;
}

}  // namespace

namespace {

// Whether this robot and a lower-numbered teammate have both published
// RoleAttacker for longer than a handover (RankByBall keeps the times).
bool AttackerConflictOutlasted(const WorldModel& world, const PredicateMemory& memory) {
  for (const auto& [robot, since] : memory.both_attack_since) {
    if (world.now() - since >= kAttackConflictTime) return true;
  }
  return false;
}

}  // namespace

const RoleDecision& FixedRoles(const WorldModel& world, PredicateMemory* memory) {
  // The live ranking runs every time, fixed or not, so its pairwise memory is
  // current when fixing ends.
  const RoleDecision live = EvaluateRoles(world, memory);
  RoleLock& lock = memory->role_lock;
  const Time now = world.now();
  if (!RolesFixedNow(world, memory)) {
    lock.active = false;
    lock.decision = live;
    lock.live_time = now;
    lock.has_live = true;
    return lock.decision;
  }
  const bool in_commitment = world.commitment().active();
  if (!lock.active) {
    // Fixing starts: keep the decision of the last evaluation before it (the
    // one the robot started the pass or set piece with), unless there was none
    // lately; the world may have moved since the fixing event.
    // Without one the robot has just joined (started, restarted, or came back
    // into play) and decides alone.
    constexpr Duration kLiveHorizon = Seconds(1.0);
    lock.alone = !lock.has_live || now - lock.live_time > kLiveHorizon;
    if (lock.alone) lock.decision = Alone(world, live);
    lock.active = true;
    lock.without_ball = !world.OwnKnowsBall();
    lock.team_without_ball = !world.BallOfTeam().has_value();
    lock.episode = world.referee().episode();
  } else if (!in_commitment && lock.decision.role == Role::kAttacker &&
             lock.episode == world.referee().episode() &&
             (lock.alone ? TeammateAttacks(world) : AttackerConflictOutlasted(world, *memory))) {
    // Two fixed attackers: this one joined before it heard its teammates
    // (discovery can outlast the join wait; the referee's command can come
    // after its first decision), or the two fixed on estimates that differ.
    // Neither would yield on its own; the one that decided alone, else the
    // higher number, does.
    lock.decision = Alone(world, lock.decision);
  } else if (!in_commitment && lock.episode == world.referee().episode() &&
             ((lock.without_ball && world.OwnKnowsBall()) ||
              (lock.team_without_ball && world.BallOfTeam()))) {
    // The ball is found: by this robot, or by a teammate when nobody knew it
    // (the defender that did not search must now receive or defend by it).
    lock.decision = Alone(world, live);
    lock.without_ball = !world.OwnKnowsBall();
    lock.team_without_ball = false;
  } else if (!in_commitment && lock.episode != world.referee().episode()) {
    // A new episode fixes the roles again for everyone at once: the
    // teammates' published roles are the old episode's.
    lock.decision = live;
    lock.alone = false;
    lock.without_ball = !world.OwnKnowsBall();
    lock.team_without_ball = !world.BallOfTeam().has_value();
    lock.episode = world.referee().episode();
  }
  return lock.decision;
}

}  // namespace petrel::wisdom
