// Defending and searching primitive actions: Move2DefenderPosition, CoverGoal,
// CoverGoalFollowingBall, FollowBallOnDistance, Move2OwnPenaltyArea,
// SearchBallAllOver, SearchBallDefend, SearchBallRandomly and the four corner
// searches.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "action_helpers.h"
#include "registration.h"

namespace petrel::atlas::internal {
namespace {

// Keeps a field player's target out of our goal area (the keeper's place).
Vec2 OutOfOwnGoalArea(const ActionContext& c, Vec2 p) {
  if (c.team.goalkeeper) return p;
  const double edge = -c.field.half_length() + c.field.goal_area_depth + c.robot_radius + 0.1;
  if (c.field.InOwnGoalArea(p, c.robot_radius)) p.x = edge;
  return p;
}

// The defender's home: the world model's DefenderPosition, else 2 m in front of
// our goal (wisdom's default), facing the field.
Pose2D DefenderHome(const ActionContext& c) {
  if (c.team.postures.defender) return *c.team.postures.defender;
  return {c.field.own_goal().x + 2.0, 0.0, 0.0};
}

class Move2DefenderPosition final : public Action {
 public:
  explicit Move2DefenderPosition(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Goes to the defender's position (the world model's, else 2 m in front of our goal), "
           "facing the field.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    const Pose2D p = DefenderHome(c);
    Navigate(out, p).ball_is_obstacle = true;
    return AtPose(c, p) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
};

class CoverGoal final : public Action {
 public:
  explicit CoverGoal(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Stands on the line from the ball to the centre of our goal, between 1.2 and 2.6 m "
           "from it, facing the ball: the smallest open angle for a shot.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    if (!c.ball_known()) {
      Navigate(out, DefenderHome(c));
      return ActionStatus::kRunning;
    }
    const Vec2 goal = c.field.own_goal();
    const Vec2 ball = c.ball.position;
    const double r = std::clamp(0.5 * wisdom::Distance(ball, goal), 1.2, 2.6);
    const Vec2 p = OutOfOwnGoalArea(c, goal + r * Unit(ball - goal));
    const Pose2D pose = Facing(p, ball);
    Navigate(out, pose).ball_is_obstacle = true;
    return AtPose(c, pose, 0.15, 0.2) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
};

class CoverGoalFollowingBall final : public Action {
 public:
  explicit CoverGoalFollowingBall(const ActionArgs& a) : distance_(a.Number("distance")) {}
  static ArgList ProvidedArgs() {
    return {InputArg<double>("distance", 2.0, "distance kept from the ball [m]")};
  }
  static const char* Doc() {
    return "Covers our goal on the ball's line to it while keeping `distance` from the ball.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    if (!c.ball_known()) return ActionStatus::kRunning;
    const Vec2 goal = c.field.own_goal();
    const Vec2 ball = c.ball.position;
    Vec2 p = ball + distance_ * Unit(goal - ball);
    if (p.x < goal.x + 1.0) p.x = goal.x + 1.0;
    p = OutOfOwnGoalArea(c, p);
    const Pose2D pose = Facing(p, ball);
    NavigationGoal& g = Navigate(out, pose);
    g.keep_out.push_back({ball, std::max(0.0, distance_ - c.robot_radius - 0.3)});
    return AtPose(c, pose, 0.15, 0.2) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }

 private:
  double distance_;
};

class FollowBallOnDistance final : public Action {
 public:
  explicit FollowBallOnDistance(const ActionArgs& a) : distance_(a.Number("distance")) {}
  static ArgList ProvidedArgs() {
    return {InputArg<double>("distance", 2.0, "distance kept from the ball [m]")};
  }
  static const char* Doc() {
    return "Follows the ball at `distance`, 30 degrees off its line to our goal on the side of "
           "the field's centre, ready to take over if the attacker loses it.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    if (!c.ball_known()) return ActionStatus::kRunning;
    const Vec2 ball = c.ball.position;
    const Vec2 u = Unit(c.field.own_goal() - ball);
    const Vec2 a = ball + distance_ * Rotate(u, 0.52), b = ball + distance_ * Rotate(u, -0.52);
    Vec2 p = std::abs(a.y) < std::abs(b.y) ? a : b;
    p = OutOfOwnGoalArea(c, p);
    const Pose2D pose = Facing(p, ball);
    NavigationGoal& g = Navigate(out, pose);
    g.keep_out.push_back({ball, std::max(0.0, distance_ - c.robot_radius - 0.3)});
    return AtPose(c, pose, 0.2, 0.2) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }

 private:
  double distance_;
};

class Move2OwnPenaltyArea final : public Action {
 public:
  explicit Move2OwnPenaltyArea(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() { return "Goes 0.4 m into our penalty area facing the field."; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    // Inside our penalty area (IsAtOwnPenaltyArea), outside the goal area.
    const Pose2D p{-c.field.half_length() + c.field.penalty_area_depth - 0.4, 0.0, 0.0};
    Navigate(out, p).ball_is_obstacle = true;
    return AtPose(c, p) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
};

// Drives a list of waypoints in a loop while turning to look around; succeeds
// once the robot's own camera sees the ball.
class WaypointSearch : public Action {
 public:
  void OnStart(const ActionContext& /*c*/) override { started_ = false; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    if (waypoints_.empty()) waypoints_ = Waypoints(c);
    if (!started_) {
      // Start with the nearest waypoint.
      std::size_t best = 0;
      for (std::size_t i = 1; i < waypoints_.size(); ++i) {
        if (wisdom::Distance(waypoints_[i], c.pose.position()) <
            wisdom::Distance(waypoints_[best], c.pose.position())) {
          best = i;
        }
      }
      next_ = best;
      started_ = true;
    }
    if (wisdom::Distance(c.pose.position(), waypoints_[next_]) < 0.3) {
      next_ = NextIndex(c, next_);
    }
    const Vec2 w = waypoints_[next_];
    NavigationGoal& g = Navigate(out, {w.x, w.y, LookHeading(c)}, speed_);
    g.ball_is_obstacle = true;
    g.max_rotation = 2.0;
    out->note = "searching the ball";
    return c.ball_seen_by_self ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }

 protected:
  virtual std::vector<Vec2> Waypoints(const ActionContext& c) = 0;
  virtual std::size_t NextIndex(const ActionContext& /*c*/, std::size_t i) {
    return (i + 1) % waypoints_.size();
  }
  // Default: keep turning (the omnidirectional camera still has blind spots).
  virtual double LookHeading(const ActionContext& c) {
    return wisdom::WrapAngle(c.pose.theta + 1.0);
  }
  std::vector<Vec2> waypoints_;
  double speed_ = 2.0;

 private:
  std::size_t next_ = 0;
  bool started_ = false;
};

class SearchBallAllOver final : public WaypointSearch {
 public:
  explicit SearchBallAllOver(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Tours the whole field (six waypoints) turning to look around, until its own camera "
           "sees the ball.";
  }

 protected:
  std::vector<Vec2> Waypoints(const ActionContext& c) override {
    const double x = 0.55 * c.field.half_length(), y = 0.58 * c.field.half_width();
    return {{-x, -y}, {-x, y}, {0, y}, {0, -y}, {x, -y}, {x, y}};
  }
};

class SearchBallDefend final : public WaypointSearch {
 public:
  explicit SearchBallDefend(const ActionArgs&) { speed_ = 1.2; }
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Describes a trapeze in front of our goal, facing the field, until its own camera "
           "sees the ball.";
  }

 protected:
  std::vector<Vec2> Waypoints(const ActionContext& c) override {
    const double gx = -c.field.half_length();
    const double front = gx + c.field.penalty_area_depth + 0.4;
    const double back = gx + c.field.goal_area_depth + c.robot_radius + 0.4;
    return {{back, -2.2}, {front, -1.0}, {front, 1.0}, {back, 2.2}};
  }
  std::size_t NextIndex(const ActionContext&, std::size_t i) override {
    // Back and forth along the trapeze.
    if (forward_ && i + 1 == waypoints_.size()) forward_ = false;
    if (!forward_ && i == 0) forward_ = true;
    return forward_ ? i + 1 : i - 1;
  }
  double LookHeading(const ActionContext&) override { return 0.0; }

 private:
  bool forward_ = true;
};

class SearchBallRandomly final : public WaypointSearch {
 public:
  explicit SearchBallRandomly(const ActionArgs& a)
      : seed_(static_cast<std::uint64_t>(a.Number("seed"))) {}
  static ArgList ProvidedArgs() {
    return {InputArg<double>("seed", 0.0, "added to the robot number to seed the waypoints")};
  }
  static const char* Doc() {
    return "Drives to random (seeded) spots of the field turning to look around, until its own "
           "camera sees the ball.";
  }

 protected:
  std::vector<Vec2> Waypoints(const ActionContext& c) override {
    std::mt19937_64 rng(seed_ + static_cast<std::uint64_t>(c.robot) * 7919u);
    std::uniform_real_distribution<double> x(-0.75 * c.field.half_length(),
                                             0.75 * c.field.half_length());
    std::uniform_real_distribution<double> y(-0.8 * c.field.half_width(),
                                             0.8 * c.field.half_width());
    std::vector<Vec2> w;
    for (int i = 0; i < 16; ++i) w.push_back({x(rng), y(rng)});
    return w;
  }

 private:
  std::uint64_t seed_;
};

// Goes near one corner and sweeps its look over it.
class CornerSearch final : public Action {
 public:
  CornerSearch(double sx, double sy) : sx_(sx), sy_(sy) {}
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    const Vec2 corner{sx_ * c.field.half_length(), sy_ * c.field.half_width()};
    // wisdom's CornerSearchPosition: 2 m inside the corner along both lines.
    const Vec2 spot = corner - Vec2{sx_ * 2.0, sy_ * 2.0};
    double heading = AngleOf(corner - spot);
    if (wisdom::Distance(c.pose.position(), spot) < 0.3) {
      heading += 0.8 * std::sin(wisdom::ToSeconds(c.now));  // sweep
    }
    Navigate(out, {spot.x, spot.y, heading}).ball_is_obstacle = true;
    out->note = "searching a corner";
    return c.ball_seen_by_self ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }

 private:
  double sx_, sy_;
};

template <int kSx, int kSy>
class CornerSearchOf final : public Action {
 public:
  explicit CornerSearchOf(const ActionArgs&) : impl_(kSx, kSy) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Goes 2 m inside the corner (left: +y, seen from our goal) and sweeps its look over "
           "it until its own camera sees the ball.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override { return impl_.Act(c, out); }

 private:
  CornerSearch impl_;
};

}  // namespace

void RegisterDefendActions(const Registrar& r) {
  r.Add<Move2DefenderPosition>("Move2DefenderPosition");
  r.Add<CoverGoal>("CoverGoal");
  r.Add<CoverGoalFollowingBall>("CoverGoalFollowingBall");
  r.Add<FollowBallOnDistance>("FollowBallOnDistance");
  r.Add<Move2OwnPenaltyArea>("Move2OwnPenaltyArea");
  r.Add<SearchBallAllOver>("SearchBallAllOver");
  r.Add<SearchBallDefend>("SearchBallDefend");
  r.Add<SearchBallRandomly>("SearchBallRandomly");
  r.Add<CornerSearchOf<1, 1>>("SearchOppLeftCorner");
  r.Add<CornerSearchOf<1, -1>>("SearchOppRightCorner");
  r.Add<CornerSearchOf<-1, 1>>("SearchOwnLeftCorner");
  r.Add<CornerSearchOf<-1, -1>>("SearchOwnRightCorner");
}

}  // namespace petrel::atlas::internal
