// Primitive actions that handle the ball: Stop, Move2Pose, Move2Ball,
// CatchBall, InterceptBall, Kick, Kick2Foul, MoveAwayFromBall,
// TurnAroundBallToOppGoal, TurnAroundBallToPartner.
#include <algorithm>
#include <cmath>

#include "action_helpers.h"
#include "ball_skills.h"
#include "registration.h"

namespace petrel::atlas::internal {

//------------------------------------------ skills -----------------------------------------------

ActionStatus CatchSkill(const ActionContext& c, ActionOutput* out) {
  HoldBall(out);
  if (c.has_ball) {
    out->motion = MotionKind::kStop;
    out->note = "holding the ball";
    return ActionStatus::kSucceeded;
  }
  if (!c.ball_known()) {
    out->note = "no ball";
    return ActionStatus::kRunning;
  }
  const Vec2 rel = BallInRobotFrame(c);
  const double d = rel.norm();
  const Vec2 vb = ToRobot(c, c.ball.velocity);
  if (d > 1.2) {
    // Far: drive to a point short of where the ball will be, facing it.
    const Vec2 lead = c.ball.position + 0.3 * c.ball.velocity;
    const Vec2 p = lead - (c.hold_distance + 0.3) * Unit(lead - c.pose.position());
    Navigate(out, Facing(p, lead), 2.5);
    out->note = "approaching the ball";
    return ActionStatus::kRunning;
  }
  // Near: steer the mouth onto the ball, matching its velocity, so it enters slowly.
  const double e = std::atan2(rel.y, rel.x);
  const double wz = std::clamp(5.0 * e, -4.0, 4.0);
  double vx = vb.x;
  // Keep closing in at >= 0.25 m/s until the drum has it (no slow asymptote).
  if (std::abs(e) < 0.35) vx += std::clamp(1.5 * (rel.x - c.hold_distance) + 0.25, -0.6, 0.8);
  const double vy = vb.y + std::clamp(3.0 * rel.y, -1.0, 1.0);
  out->motion = MotionKind::kTwist;
  out->twist = {vx, vy, wz};
  out->note = "trapping the ball";
  return ActionStatus::kRunning;
}

ActionStatus TurnWithBallSkill(const ActionContext& c, const Vec2& target, ActionOutput* out) {
  const double e = HeadingErrorTo(c, target);
  if (c.has_ball) {
    HoldBall(out);
    out->motion = MotionKind::kTwist;
    out->twist = {0.0, 0.0, std::clamp(3.0 * e, -1.5, 1.5)};
    out->note = "turning with the ball";
    return std::abs(e) < 0.06 ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
  ReleaseBall(out);
  if (!c.ball_known()) {
    out->note = "no ball";
    return ActionStatus::kRunning;
  }
  // Orbit the ball until ball and target are straight ahead.
  const Vec2 ball = c.ball.position;
  const double radius = c.hold_distance + 0.2;
  const Vec2 from_ball = c.pose.position() - ball;
  const double phi = AngleOf(from_ball);
  const double phi_goal = AngleOf(ball - target);
  const double dphi = wisdom::WrapAngle(phi_goal - phi);
  const double r = from_ball.norm();
  const Vec2 radial = Unit(from_ball);
  const Vec2 tangent = Rotate(radial, dphi >= 0 ? 0.5 * kPi : -0.5 * kPi);
  const double speed = std::min(1.2, 2.0 * std::abs(dphi) * radius);
  const Vec2 v = speed * tangent + std::clamp(2.5 * (radius - r), -1.0, 1.0) * radial;
  const double eh = HeadingErrorTo(c, ball);
  FieldTwist(c, v, std::clamp(5.0 * eh, -5.0, 5.0), out);
  out->note = "turning around the ball";
  return std::abs(dphi) < 0.12 && std::abs(eh) < 0.12 && std::abs(r - radius) < 0.1
             ? ActionStatus::kSucceeded
             : ActionStatus::kRunning;
}

namespace {

//------------------------------------------ actions ----------------------------------------------

class Stop final : public Action {
 public:
  explicit Stop(const ActionArgs& a) : halt_(a.Bool("halt")) {}
  static ArgList ProvidedArgs() {
    return {InputArg<bool>("halt", false,
                           "zero wheel speed at once, without the deceleration ramp (the "
                           "referee's STOP)")};
  }
  static const char* Doc() { return "Stands still; keeps a held ball in the drum."; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    out->motion = halt_ ? MotionKind::kHalt : MotionKind::kStop;
    if (c.has_ball) HoldBall(out);
    return ActionStatus::kSucceeded;
  }

 private:
  bool halt_;
};

class Move2Pose final : public Action {
 public:
  explicit Move2Pose(const ActionArgs& a)
      : target_{a.Number("x"), a.Number("y"), a.Number("theta")},
        max_speed_(a.Number("max_speed")) {}
  static ArgList ProvidedArgs() {
    return {InputArg<double>("x", 0.0, "target x [m]"), InputArg<double>("y", 0.0, "target y [m]"),
            InputArg<double>("theta", 0.0, "target heading [rad]"),
            InputArg<double>("max_speed", 3.5, "[m/s]")};
  }
  static const char* Doc() { return "Goes to the pose (x, y, theta) around obstacles."; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    Navigate(out, target_, max_speed_).ball_is_obstacle = true;
    if (c.has_ball) HoldBall(out);
    return AtPose(c, target_, 0.05, 0.05) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }

 private:
  Pose2D target_;
  double max_speed_;
};

class Move2Ball final : public Action {
 public:
  explicit Move2Ball(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Goes close to the ball (inside close_to_ball_on), facing it (CloseToBall).";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    if (!c.ball_known()) {
      out->note = "no ball";
      return ActionStatus::kRunning;
    }
    const Vec2 lead = c.ball.position + 0.3 * c.ball.velocity;
    // A little inside CloseToBall's distance (wisdom's close_to_ball_on).
    const double stop = std::max(c.hold_distance + 0.03, c.team.thresholds.close_to_ball_on - 0.08);
    const Vec2 p = lead - stop * Unit(lead - c.pose.position());
    Navigate(out, Facing(p, lead));
    const bool close = BallDistance(c) < c.team.thresholds.close_to_ball_on &&
                       std::abs(HeadingErrorTo(c, c.ball.position)) < 0.25;
    return close ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
};

class CatchBall final : public Action {
 public:
  explicit CatchBall(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Lowers the drum and drives the mouth onto the ball, matching its speed, until HasBall.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    return CatchSkill(c, out);
  }
};

class InterceptBall final : public Action {
 public:
  explicit InterceptBall(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Goes to the earliest point of the rolling ball's path it can reach first, facing the "
           "ball, and traps it.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    const double speed = c.ball.velocity.norm();
    if (c.has_ball || !c.ball_known() || speed < 0.3 || BallDistance(c) < 1.2) {
      return CatchSkill(c, out);
    }
    HoldBall(out);
    const Vec2 dir = Unit(c.ball.velocity);
    const double reach_speed = 0.7 * c.max_speed;
    Vec2 meet = c.ball.position;
    for (double t = 0.0; t <= 4.0; t += 0.05) {
      const double travel = std::min(speed * t - 0.5 * c.ball_deceleration * t * t,
                                     speed * speed / (2 * c.ball_deceleration));
      meet = c.ball.position + travel * dir;
      const double need = wisdom::Distance(meet, c.pose.position()) - c.hold_distance;
      if (need <= reach_speed * std::max(0.0, t - 0.3)) break;
    }
    if (!c.field.InField(meet, 0.3)) meet = c.ball.position;
    // Stand so the ball runs into the mouth: facing where it comes from.
    const Pose2D stand = Facing(meet + c.hold_distance * dir, meet);
    Navigate(out, stand);
    out->note = "intercepting";
    return ActionStatus::kRunning;
  }
};

class Kick final : public Action {
 public:
  explicit Kick(const ActionArgs& a)
      : strength_(std::clamp(a.Number("strength"), 0.0, 1.0)),
        lob_(std::max(0.0, a.Number("lob_angle"))) {}
  static ArgList ProvidedArgs() {
    return {InputArg<double>("strength", 1.0, "fraction of the full impulse, [0, 1]"),
            InputArg<double>("lob_angle", 0.0, "elevation [rad]; 0 for a flat kick")};
  }
  static const char* Doc() {
    return "Kicks the ball in the robot's heading; in a long pass (the partner known) with the "
           "strength that makes the ball arrive at the partner at 0.8 m/s, as Kick2Foul does, "
           "else with strength; without a working kicker (KickerOn false) pushes it "
           "forward instead.";
  }
  void OnStart(const ActionContext& c) override {
    started_ = c.now;
    done_ = false;
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    if (done_) {
      ReleaseBall(out);
      return ActionStatus::kSucceeded;
    }
    const double elapsed = wisdom::ToSeconds(c.now - started_);
    if (!c.kicker_operational) {
      // A final push: drive through the ball with the drum lifted.
      ReleaseBall(out);
      out->motion = MotionKind::kTwist;
      out->twist = {1.5, 0.0, 0.0};
      if (elapsed > 0.5) done_ = true;
      return done_ ? ActionStatus::kSucceeded : ActionStatus::kRunning;
    }
    const Vec2 rel = BallInRobotFrame(c);
    const bool in_front = c.has_ball || (c.ball_known() && rel.x < c.hold_distance + 0.1 &&
                                         rel.x > 0.0 && std::abs(rel.y) < 0.1);
    if (in_front) {
      // A long pass (BehaviorDynamicPassTaker) is a pass, not a shot: a ball
      // arriving at full speed could not be caught by the partner's drum.
      double strength = strength_;
      const std::optional<Pose2D> partner = c.team.PartnerPose();
      if (c.team.pass == wisdom::RelationalBehavior::kLongPass && partner) {
        const double d =
            wisdom::Distance(partner->position(), c.pose.position()) - c.hold_distance - 0.3;
        strength = PassStrength(c, std::max(0.5, d));
      }
      out->kick = KickRequest{strength, lob_};
      ReleaseBall(out);
      done_ = true;
      return ActionStatus::kSucceeded;
    }
    out->note = "no ball in front";
    return elapsed > 1.0 ? ActionStatus::kFailed : ActionStatus::kRunning;
  }

 private:
  double strength_, lob_;
  wisdom::Time started_{0};
  bool done_ = false;
};

class Kick2Foul final : public Action {
 public:
  explicit Kick2Foul(const ActionArgs& a) : arrive_(a.Number("arrive_speed")) {}
  static ArgList ProvidedArgs() {
    return {InputArg<double>("arrive_speed", 0.8, "ball speed wanted at the receiver [m/s]")};
  }
  static const char* Doc() {
    return "Passes to the partner (else towards the field's centre): catches the ball, turns to "
           "the receiver, kicks with the strength that makes the ball arrive at arrive_speed.";
  }
  void OnStart(const ActionContext& /*c*/) override { kicked_ = false; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    if (kicked_) {
      ReleaseBall(out);
      return ActionStatus::kSucceeded;
    }
    Vec2 aim{0.0, 0.0};
    if (const auto p = c.team.PartnerPose()) aim = p->position();
    if (!c.has_ball) {
      CatchSkill(c, out);
      return ActionStatus::kRunning;
    }
    if (TurnWithBallSkill(c, aim, out) != ActionStatus::kSucceeded) return ActionStatus::kRunning;
    const double d = wisdom::Distance(aim, c.pose.position()) - c.hold_distance - 0.3;
    out->kick = KickRequest{PassStrength(c, std::max(0.5, d), arrive_), 0.0};
    ReleaseBall(out);
    kicked_ = true;
    return ActionStatus::kSucceeded;
  }

 private:
  double arrive_;
  bool kicked_ = false;
};

class MoveAwayFromBall final : public Action {
 public:
  explicit MoveAwayFromBall(const ActionArgs& a) : distance_(a.Number("distance")) {}
  static ArgList ProvidedArgs() {
    return {InputArg<double>("distance", 1.2, "how far from the ball to go [m]")};
  }
  static const char* Doc() {
    return "Lets the ball go and backs away from it, sideways, leaving it for a teammate.";
  }
  void OnStart(const ActionContext& /*c*/) override { have_target_ = false; }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    if (!c.ball_known()) return ActionStatus::kRunning;
    const Vec2 ball = c.ball.position;
    if (!have_target_) {
      const Vec2 back = Unit(c.pose.position() - ball);
      target_ = ball + distance_ * Unit(back + 0.6 * Rotate(back, 0.5 * kPi));
      have_target_ = true;
    }
    NavigationGoal& g = Navigate(out, Facing(target_, ball), 1.5);
    g.ball_is_obstacle = true;
    g.ball_clearance = c.hold_distance - 0.05;
    return BallDistance(c) >= distance_ - 0.1 ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }

 private:
  double distance_;
  bool have_target_ = false;
  Vec2 target_;
};

class TurnAroundBallToOppGoal final : public Action {
 public:
  explicit TurnAroundBallToOppGoal(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Turns around the ball (or, holding it, on the spot) until ball and opponent goal are "
           "straight ahead.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    return TurnWithBallSkill(c, c.field.opponent_goal(), out);
  }
};

class TurnAroundBallToPartner final : public Action {
 public:
  explicit TurnAroundBallToPartner(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Turns around the ball (or, holding it, on the spot) until ball and partner are "
           "straight ahead; towards the field's centre without a partner.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    const auto p = c.team.PartnerPose();
    return TurnWithBallSkill(c, p ? p->position() : Vec2{0.0, 0.0}, out);
  }
};

}  // namespace

void RegisterBallActions(const Registrar& r) {
  r.Add<Stop>("Stop");
  r.Add<Move2Pose>("Move2Pose");
  r.Add<Move2Ball>("Move2Ball");
  r.Add<CatchBall>("CatchBall");
  r.Add<InterceptBall>("InterceptBall");
  r.Add<Kick>("Kick");
  r.Add<Kick2Foul>("Kick2Foul");
  r.Add<MoveAwayFromBall>("MoveAwayFromBall");
  r.Add<TurnAroundBallToOppGoal>("TurnAroundBallToOppGoal");
  r.Add<TurnAroundBallToPartner>("TurnAroundBallToPartner");
}

}  // namespace petrel::atlas::internal
