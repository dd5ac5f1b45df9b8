// Set-piece primitive actions: Move2FreeKickDefendPosition,
// Move2CornerKickDefendPosition, Move2ThrowInDefendPosition, Move2StartPosition,
// Move2ReceiveFoulPosition, Move2TakeFoulPosition. The positions come from
// set_piece_positions.h; these actions drive there without crossing the circle
// the rules keep clear around the ball.
#include <algorithm>
#include <functional>

#include "action_helpers.h"
#include "petrel/atlas/set_piece_positions.h"
#include "registration.h"

namespace petrel::atlas::internal {
namespace {

using PositionFn = Pose2D (*)(const ActionContext&);

// Goes to fn(context); the opponents' set pieces keep the rule circle clear.
ActionStatus GoToSetPiecePosition(const ActionContext& c, PositionFn fn, ActionOutput* out) {
  ReleaseBall(out);
  if (!c.ball_known()) {
    Navigate(out, c.start_pose).ball_is_obstacle = true;
    out->note = "no ball: start position";
    return AtPose(c, c.start_pose) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
  const Pose2D p = fn(c);
  NavigationGoal& g = Navigate(out, p);
  const double to_ball = wisdom::Distance(p.position(), c.ball.position);
  if (to_ball < 1.0) {
    // Next to the ball (the taker): line up behind it, then straight in.
    const Vec2 go =
        BehindBallApproach(c, c.ball.position, Unit(c.ball.position - p.position()), to_ball, &g);
    g.target.x = go.x;
    g.target.y = go.y;
  } else {
    g.ball_is_obstacle = true;
    g.ball_clearance = 0.6;
  }
  if (!c.team.set_piece_ours()) {
    // The body keeps out of the rule circle while getting there (centre at >= D - 5 cm,
    // or as close as the position itself where our goal area cuts the circle).
    const double d = std::min(c.rules.set_piece_opponent_distance,
                              wisdom::Distance(p.position(), c.ball.position));
    g.keep_out.push_back({c.ball.position, std::max(0.0, d - c.robot_radius - 0.05)});
  }
  return AtPose(c, p) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
}

template <PositionFn kFn>
class SetPieceMove final : public Action {
 public:
  explicit SetPieceMove(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc();
  void OnStart(const ActionContext& c) override {
    rank_ = c.ball_known() ? RankByBallDistance(c) : -1;
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ActionContext latched = c;
    latched.set_piece_rank = rank_;
    return GoToSetPiecePosition(latched, kFn, out);
  }

 private:
  int rank_ = -1;
};

template <>
const char* SetPieceMove<FreeKickDefendPosition>::Doc() {
  return "Free or goal kick: the defend position of the robot's role (Figure 11; "
         "FreeKickDefendPosition), facing the ball.";
}
template <>
const char* SetPieceMove<CornerKickDefendPosition>::Doc() {
  return "Corner kick: the position of the robot's role (Figure 12; CornerKickDefendPosition).";
}
template <>
const char* SetPieceMove<ThrowInDefendPosition>::Doc() {
  return "Throw-in: the two robots closest to the ball cover it, the others go to their start "
         "positions (Figure 13; ThrowInDefendPosition).";
}
template <>
const char* SetPieceMove<ReceiveFoulPosition>::Doc() {
  return "Static-pass receiver: between the field's centre and the ball at the rule distance "
         "(IsAtReceiveFoulPosition).";
}
template <>
const char* SetPieceMove<TakeFoulPosition>::Doc() {
  return "Static-pass taker: just behind the ball facing the receiver (IsAtTakeFoulPosition).";
}

class Move2StartPosition final : public Action {
 public:
  explicit Move2StartPosition(const ActionArgs&) {}
  static ArgList ProvidedArgs() { return {}; }
  static const char* Doc() {
    return "Goes to the robot's start position (from its WorldInfo), kept the rule distance "
           "from the ball at the other team's set piece and at a penalty.";
  }
  ActionStatus Act(const ActionContext& c, ActionOutput* out) override {
    ReleaseBall(out);
    const Pose2D target = StartPositionClearOfBall(c);
    NavigationGoal& g = Navigate(out, target);
    g.ball_is_obstacle = true;
    g.ball_clearance = 0.6;
    return AtPose(c, target) ? ActionStatus::kSucceeded : ActionStatus::kRunning;
  }
};

}  // namespace

void RegisterSetPieceActions(const Registrar& r) {
  r.Add<SetPieceMove<FreeKickDefendPosition>>("Move2FreeKickDefendPosition");
  r.Add<SetPieceMove<CornerKickDefendPosition>>("Move2CornerKickDefendPosition");
  r.Add<SetPieceMove<ThrowInDefendPosition>>("Move2ThrowInDefendPosition");
  r.Add<Move2StartPosition>("Move2StartPosition");
  r.Add<SetPieceMove<ReceiveFoulPosition>>("Move2ReceiveFoulPosition");
  r.Add<SetPieceMove<TakeFoulPosition>>("Move2TakeFoulPosition");
}

}  // namespace petrel::atlas::internal
