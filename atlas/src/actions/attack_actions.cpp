// Attacking primitive actions: Move2DribblePosition, Dribble2Goal,
// Dribble2Score, Aim2Score, Dribble2PassLane, Move2OppPenaltyArea, Move2Midfield,
// FindPassPosition, Move2DynamicPassReceivePosition.
#include <algorithm>
#include <cmath>

#include "action_helpers.h"
#include "registration.h"

namespace petrel::atlas::internal {
namespace {

// Common end of the dribbling actions: the ball is gone.
ActionStatus LostBall(ActionOutput* out) {
  out->motion = MotionKind::kStop;
  out->note = "lost the ball";
  return ActionStatus::kFailed;
}

class Move2DribblePosition final : public Action {
 public:
  explicit Move2DribblePosition(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Goes behind the ball on its line to the opponent goal, facing the goal "
           "(IsAtDribblePosition), driving around the ball.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    if (!c.ball_known()) {
      out->note = "no ball";
      return ActionStatus::kRunning;
    }
    // wisdom's DribblePosition: dribble_distance behind the ball, facing the goal.
    const Vec2 ball = c.ball.position + 0.2 * c.ball.velocity;
    Vec2 u = Unit(c.field.opponent_goal() - ball);
    double behind = c.team.thresholds.dribble_distance;
    if (c.team.postures.dribble) {
      u = wisdom::UnitVector(c.team.postures.dribble->theta);
      behind = wisdom::Distance(c.team.postures.dribble->position(), ball);
    }
    const Vec2 p = ball - behind * u;
    NavigationGoal& g = Navigate(out, {p.x, p.y, AngleOf(u)});
    const Vec2 go = BehindBallApproach(c, ball, u, behind, &g);
    g.target.x = go.x;
    g.target.y = go.y;
    return AtPose(c, {p.x, p.y, AngleOf(u)}) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
};

class Dribble2Goal final : public Action {
 public:
  explicit Dribble2Goal(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Dribbles towards the opponent goal around obstacles, at dribbling speed, until inside "
           "the opponent penalty area (never its goal area).";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    if (!c.has_ball) return LostBall(out);
    HoldBall(out);
    const double hl = c.field.half_length();
    const Vec2 target{hl - c.field.penalty_area_depth + 0.6, std::clamp(0.5 * c.pose.y, -1.5, 1.5)};
    const Vec2 aim = BestAimPoint(c, c.pose.position());
    NavigationGoal& g = Navigate(out, Facing(target, aim));
    g.target.theta = AngleOf(aim - c.pose.position());
    DribbleLimits(&g);
    out->note = "dribbling to goal";
    return c.field.InOpponentPenaltyArea(c.pose.position()) ? ActionStatus::kSucceeded
                                                            : ActionStatus::kRunning;
  }
};

class Dribble2Score final : public Action {
 public:
  explicit Dribble2Score(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Dribbles to a shooting spot in front of the goal, away from obstacles, and aligns "
           "with the freest part of the goal (ShootingOpportunity).";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    if (!c.has_ball) return LostBall(out);
    HoldBall(out);
    const double hl = c.field.half_length();
    const Vec2 spot{hl - 3.2, std::clamp(c.pose.y, -2.0, 2.0)};
    const Vec2 aim = BestAimPoint(c, spot);
    NavigationGoal& g = Navigate(out, Facing(spot, aim));
    DribbleLimits(&g);
    if (wisdom::Distance(c.pose.position(), spot) < 0.4) {
      // Close enough: only align.
      g.target = {c.pose.x, c.pose.y, AngleOf(aim - c.pose.position())};
    }
    return ShootingOpportunity(c) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
};

class Aim2Score final : public Action {
 public:
  explicit Aim2Score(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Dribbles along a diagonal in front of the goal, facing the freest aim point, until a "
           "shot is open (ShootingOpportunity).";
  }
  void OnStart(const ActionContext& c) override { side_ = c.pose.y >= 0 ? 1.0 : -1.0; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    if (!c.has_ball) return LostBall(out);
    HoldBall(out);
    const double hl = c.field.half_length();
    // From (hl - 3.5, side * 1.8) to (hl - 2.6, -side * 1.8), then back.
    const Vec2 end{hl - 2.6, -side_ * 1.8};
    if (wisdom::Distance(c.pose.position(), end) < 0.3) side_ = -side_;
    const Vec2 aim = BestAimPoint(c, c.pose.position());
    NavigationGoal& g = Navigate(out, {end.x, end.y, AngleOf(aim - c.pose.position())});
    DribbleLimits(&g);
    g.max_speed = 1.0;
    return ShootingOpportunity(c) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }

 private:
  double side_ = 1.0;
};

// The pass after a dribble (issue 16, BehaviorFoulTaker's alternative to the
// direct pass): the lane to the receiver is blocked, so the taker carries the
// ball sideways, across that lane and away from the opponent that blocks it,
// facing the receiver all the way, until the lane clears (FoulPassLaneClear
// ends it in the net) or it has gone `distance`, where it waits with the ball.
class Dribble2PassLane final : public Action {
 public:
  explicit Dribble2PassLane(const ActionArgs& a) : distance_(a.Number("distance")) {}
  static ArgList ProvidedArgs() {
    return {InputArg<double>("distance", 1.5, "how far sideways to carry the ball at most [m]")};
  }
  static const char* Doc() {
    return "Holding the ball, dribbles across the line to the partner, away from the opponent "
           "nearest to that line, facing the partner, up to `distance` from where it started; "
           "succeeds there (FoulPassLaneClear ends it earlier in the net).";
  }
  void OnStart(const ActionContext& /*c*/) override { started_ = false; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    if (!c.has_ball) return LostBall(out);
    HoldBall(out);
    const auto partner = c.team.PartnerPose();
    const Vec2 aim = partner ? partner->position() : Vec2{0.0, 0.0};
    if (!started_) {
      started_ = true;
      from_ = c.pose.position();
      target_ = SideStep(c, aim);
    }
    NavigationGoal& g = Navigate(out, Facing(target_, aim));
    g.target.theta = AngleOf(aim - c.pose.position());
    DribbleLimits(&g);
    out->note = "dribbling to open the lane to the partner";
    return wisdom::Distance(c.pose.position(), from_) >= distance_ - kArrivedDistance
               ? ActionStatus::kSucceeded
               : ActionStatus::kRunning;
  }

 private:
  // `distance` across the line from the robot to @p aim, on the side away from
  // the opponent nearest to that line (teammates are not opponents), inside
  // the field by a robot's width.
  Vec2 SideStep(const ActionContext& c, const Vec2& aim) const {
    const Vec2 me = c.pose.position();
    const Vec2 along = Unit(aim - me);
    const Vec2 across{-along.y, along.x};
    double nearest = 1e9, side = 1.0;
    for (const wisdom::Obstacle& o : c.obstacles) {
      bool teammate = false;
      for (const wisdom::WorldInfo& t : c.team.teammates) {
        teammate = teammate || wisdom::Distance(o.position, t.pose.position()) <=
                                   c.team.thresholds.teammate_obstacle_radius;
      }
      const double d = wisdom::DistanceToSegment(o.position, me, aim);
      if (teammate || d >= nearest) continue;
      nearest = d;
      const Vec2 rel = o.position - me;
      side = rel.x * across.x + rel.y * across.y > 0.0 ? -1.0 : 1.0;
    }
    // Prefer the side that stays inside the field.
    const double mx = c.field.half_length() - 2.0 * c.robot_radius;
    const double my = c.field.half_width() - 2.0 * c.robot_radius;
    Vec2 t = me + (side * distance_) * across;
    if (std::abs(t.x) > mx || std::abs(t.y) > my) {
      const Vec2 other = me - (side * distance_) * across;
      if (std::abs(other.x) <= mx && std::abs(other.y) <= my) t = other;
    }
    return {std::clamp(t.x, -mx, mx), std::clamp(t.y, -my, my)};
  }

  double distance_;
  bool started_ = false;
  Vec2 from_;
  Vec2 target_;
};

class Move2OppPenaltyArea final : public Action {
 public:
  explicit Move2OppPenaltyArea(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Goes 0.4 m into the opponent penalty area facing the goal; succeeds there or "
           "once its own camera sees the ball.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    // Inside the area (IsAtOppPenaltyArea), well clear of its goal area.
    const Pose2D p{c.field.half_length() - c.field.penalty_area_depth + 0.4, 0.0, 0.0};
    Navigate(out, p).ball_is_obstacle = true;
    return AtPose(c, p) || c.ball_seen_by_self ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
};

class Move2Midfield final : public Action {
 public:
  explicit Move2Midfield(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Goes just inside our half at the centre spot, facing the opponent goal.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    // wisdom's MidfieldPosition: just inside our half at the centre spot.
    const Pose2D p{-(c.robot_radius + 0.3), 0.0, 0.0};
    Navigate(out, p).ball_is_obstacle = true;
    return AtPose(c, p) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
};

// Scores candidate receiving spots ahead of the ball (shared by FindPassPosition
// and the long-pass receive position).
Vec2 ChoosePassPosition(const ActionContext& c, const Vec2& previous, bool have_previous) {
  const Vec2 ball = c.ball.position;
  const Vec2 me = c.pose.position();
  const double hl = c.field.half_length(), hw = c.field.half_width();
  auto score = [&](const Vec2& p) {
    const double d_ball = wisdom::Distance(p, ball);
    double s = 2.0 * std::min(1.0, LineClearance(c, ball, p) / 1.0) +
               2.0 * std::min(1.0, LineClearance(c, p, c.field.opponent_goal()) / 1.0) -
               0.25 * wisdom::Distance(p, me);
    if (d_ball < 2.5 || d_ball > 6.0) s -= 2.0;
    if (c.field.InOpponentPenaltyArea(p, 0.3)) s -= 3.0;
    return s;
  };
  Vec2 best = have_previous ? previous : me;
  double best_score = have_previous ? score(previous) + 0.5 : -1e9;  // hysteresis
  for (double x = std::max(ball.x + 1.0, -2.0); x <= hl - c.field.penalty_area_depth - 0.3;
       x += 0.5) {
    for (double y = -hw + 1.0; y <= hw - 1.0; y += 0.5) {
      const Vec2 p{x, y};
      const double s = score(p);
      if (s > best_score) {
        best_score = s;
        best = p;
      }
    }
  }
  return best;
}

class FindPassPosition final : public Action {
 public:
  explicit FindPassPosition(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Goes to a spot ahead of the ball with free lines from the ball and to the opponent "
           "goal, facing the ball (for a long pass).";
  }
  void OnStart(const ActionContext& /*c*/) override { have_ = false; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    if (!c.ball_known()) return ActionStatus::kRunning;
    target_ = ChoosePassPosition(c, target_, have_);
    have_ = true;
    NavigationGoal& g = Navigate(out, Facing(target_, c.ball.position));
    g.ball_is_obstacle = true;
    g.ball_clearance = 1.0;
    return wisdom::Distance(c.pose.position(), target_) < 0.15 ? ActionStatus::kSucceeded
                                                               : ActionStatus::kRunning;
  }

 private:
  Vec2 target_;
  bool have_ = false;
};

class Move2DynamicPassReceivePosition final : public Action {
 public:
  explicit Move2DynamicPassReceivePosition(const ActionArgs& a) : pass_(a.String("pass")) {}
  static ArgList ProvidedArgs() {
    return {InputArg<std::string>("pass", "auto",
                                  "\"short\", \"long\" or \"auto\" (the partner's "
                                  "DoingShortPass/DoingLongPass flag)")};
  }
  static const char* Doc() {
    return "Short pass: stands short_pass_receive_distance in front of the partner (the ball "
           "between them), facing it. Long pass: holds its pass position facing the partner.";
  }
  void OnStart(const ActionContext& /*c*/) override { have_ = false; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    if (!c.ball_known()) return ActionStatus::kRunning;
    const bool is_short =
        pass_ == "short" ||
        (pass_ == "auto" && c.team.pass == wisdom::RelationalBehavior::kShortPass);
    const Vec2 ball = c.ball.position;
    if (!have_) {
      here_ = c.pose.position();
      have_ = true;
    }
    // wisdom's DynamicPassReceivePosition (or the world model's own target).
    Pose2D p = Facing(here_, ball);
    if (c.team.postures.dynamic_pass_receive) {
      p = *c.team.postures.dynamic_pass_receive;
    } else if (const auto partner = c.team.PartnerPose()) {
      const Vec2 q = partner->position();
      const Vec2 at = is_short ? q + c.team.thresholds.short_pass_receive_distance *
                                         wisdom::UnitVector(partner->theta)
                               : here_;
      p = Facing(at, q);
    }
    NavigationGoal& g = Navigate(out, p, 2.0);
    g.ball_is_obstacle = true;
    g.ball_clearance = 0.6;
    return AtPose(c, p) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }

 private:
  std::string pass_;
  Vec2 here_;
  bool have_ = false;
};

}  // namespace

void RegisterAttackActions(const Registrar& r) {
  r.Add<Move2DribblePosition>("Move2DribblePosition");
  r.Add<Dribble2Goal>("Dribble2Goal");
  r.Add<Dribble2Score>("Dribble2Score");
  r.Add<Aim2Score>("Aim2Score");
  r.Add<Dribble2PassLane>("Dribble2PassLane");
  r.Add<Move2OppPenaltyArea>("Move2OppPenaltyArea");
  r.Add<Move2Midfield>("Move2Midfield");
  r.Add<FindPassPosition>("FindPassPosition");
  r.Add<Move2DynamicPassReceivePosition>("Move2DynamicPassReceivePosition");
}

}  // namespace petrel::atlas::internal
