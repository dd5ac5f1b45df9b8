// The kicker and the ball handler: the two devices that act on the ball.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "petrel/sim/simulation.h"
#include "state_impl.h"

namespace petrel::sim {
namespace {

// Hold-loop gains of the drum [1/s^2, 1/s]: a critically damped spring on the
// ball towards the hold point, force-limited by RobotSpec::handler_max_accel.
constexpr double kHoldStiffness = 400.0;
constexpr double kHoldDamping = 40.0;
// After a kick or a loss the same robot cannot grab for this long [s].
constexpr double kNoGrabAfterKick = 0.3;
constexpr double kNoGrabAfterLoss = 0.3;

struct RobotFrame {
  double x, y, yaw, c, s;  // pose and cos/sin of the heading
  double vx, vy, wz;       // world velocity and yaw rate
};

RobotFrame FrameOf(const Model::Impl& m, const mjData& d, int robot) {
  const RobotIds& ids = m.robot_ids[static_cast<std::size_t>(robot)];
  RobotFrame f;
  f.x = d.qpos[ids.qpos_x];
  f.y = d.qpos[ids.qpos_x + 1];
  f.yaw = d.qpos[ids.qpos_x + 2];
  f.c = std::cos(f.yaw);
  f.s = std::sin(f.yaw);
  f.vx = d.qvel[ids.dof_x];
  f.vy = d.qvel[ids.dof_x + 1];
  f.wz = d.qvel[ids.dof_x + 2];
  return f;
}

// The ball's position in the robot's frame (x ahead, y left) and its height.
void BallInRobot(const Model::Impl& m, const mjData& d, const RobotFrame& f, double* bx, double* by,
                 double* bz) {
  const double dx = d.qpos[m.ball_qpos] - f.x;
  const double dy = d.qpos[m.ball_qpos + 1] - f.y;
  *bx = f.c * dx + f.s * dy;
  *by = -f.s * dx + f.c * dy;
  *bz = d.qpos[m.ball_qpos + 2];
}

}  // namespace

namespace {

// Kick()'s checks and bookkeeping for robot @p robot, without touching the
// ball's velocity: on kKicked, @p v gets the ball's linear velocity after the
// kick (the mouth's velocity plus the plunger's) and @p flat whether it rolls.
KickResult PrepareKick(const Model& model, int robot, double strength, double lob_angle_rad,
                       State::Impl* s, mjtNum v[3], bool* flat) {
  internal::CheckRobot(model, robot);
  const Model::Impl& m = model.impl();
  mjData* d = s->data.get();
  RobotDevices& dev = s->robots[static_cast<std::size_t>(robot)];
  if (d->time < dev.next_kick_time) return KickResult::kRecharging;
  const RobotSpec& spec = m.spec.robot;
  dev.next_kick_time = d->time + spec.kick_recharge_s;
  strength = std::clamp(strength, 0.0, 1.0);
  lob_angle_rad = std::clamp(lob_angle_rad, 0.0, 1.2);

  const RobotFrame f = FrameOf(m, *d, robot);
  double bx, by, bz;
  BallInRobot(m, *d, f, &bx, &by, &bz);
  const double rb = m.spec.ball.radius;
  const double front = spec.body_radius + rb;
  const bool in_zone =
      bx > front - 0.03 && bx < front + 0.12 && std::abs(by) < 0.12 && bz < rb + 0.05;
  if (!in_zone) {
    s->Record(WorldEvent::Kind::kKickMissed, robot);
    return KickResult::kMissed;
  }
  if (s->ball_holder == robot) {
    s->ball_holder = -1;
    s->Record(WorldEvent::Kind::kReleased, robot);
  }
  // Two kickers in the same instant (KickTogether): neither may grab it
  // back for a while.
  const double until = d->time + kNoGrabAfterKick;
  const bool another_now = s->no_grab_until == until && s->no_grab_robot != robot;
  s->no_grab_robot = another_now ? -1 : robot;
  s->no_grab_until = until;

  // The plunger's speed adds to the mouth's own velocity.
  const double mouth_vx = f.vx - f.wz * (f.s * front);
  const double mouth_vy = f.vy + f.wz * (f.c * front);
  const double speed = strength * spec.kick_max_speed;
  const double horizontal = speed * std::cos(lob_angle_rad);
  v[0] = mouth_vx + horizontal * f.c;
  v[1] = mouth_vy + horizontal * f.s;
  v[2] = speed * std::sin(lob_angle_rad);
  *flat = lob_angle_rad == 0.0;
  s->Record(WorldEvent::Kind::kKick, robot);
  return KickResult::kKicked;
}

// Sets the ball's linear velocity to @p v; a flat kick leaves it rolling, a
// lob without spin. Free-joint angular velocity is in the ball's local frame.
void SetKickedBall(const Model::Impl& m, const mjtNum v[3], bool flat, mjData* d) {
  mjtNum* q = d->qvel + m.ball_dof;
  q[0] = v[0];
  q[1] = v[1];
  q[2] = v[2];
  const double rb = m.spec.ball.radius;
  mjtNum world_w[3] = {0.0, 0.0, 0.0};
  if (flat) {
    world_w[0] = -v[1] / rb;
    world_w[1] = v[0] / rb;
  }
  mjtNum local_w[3];
  mju_rotVecMatT(local_w, world_w, d->xmat + 9 * m.ball_body);
  q[3] = local_w[0];
  q[4] = local_w[1];
  q[5] = local_w[2];
}

}  // namespace

KickResult Kick(const Model& model, int robot, double strength, double lob_angle_rad,
                State* state) {
  State::Impl& s = internal::Checked(model, state);
  mjtNum v[3];
  bool flat = true;
  const KickResult r = PrepareKick(model, robot, strength, lob_angle_rad, &s, v, &flat);
  if (r == KickResult::kKicked) SetKickedBall(model.impl(), v, flat, s.data.get());
  return r;
}

std::vector<KickResult> KickTogether(const Model& model, const std::vector<KickOrder>& orders,
                                     State* state) {
  State::Impl& s = internal::Checked(model, state);
  const Model::Impl& m = model.impl();
  mjData* d = s.data.get();
  std::vector<KickResult> results;
  results.reserve(orders.size());
  const mjtNum* before = d->qvel + m.ball_dof;
  const mjtNum v0[3] = {before[0], before[1], before[2]};
  mjtNum sum[3] = {v0[0], v0[1], v0[2]};
  bool flat = true;
  int kicked = 0;
  for (const KickOrder& o : orders) {
    mjtNum v[3];
    bool order_flat = true;
    results.push_back(PrepareKick(model, o.robot, o.strength, o.lob_angle_rad, &s, v, &order_flat));
    if (results.back() != KickResult::kKicked) continue;
    for (int k = 0; k < 3; ++k) sum[k] += v[k] - v0[k];
    flat = flat && order_flat;
    ++kicked;
  }
  if (kicked > 0) SetKickedBall(m, sum, flat, d);
  return results;
}

namespace internal {

void UpdateBallHandlers(const Model& model, State::Impl* s) {
  const Model::Impl& m = model.impl();
  mjData* d = s->data.get();
  const RobotSpec& spec = m.spec.robot;
  const double rb = m.spec.ball.radius;
  const double mass = m.spec.ball.mass;
  const double hold = spec.hold_distance(rb);

  // Applied forces are rebuilt every step.
  for (int k = 0; k < 6; ++k) d->xfrc_applied[6 * m.ball_body + k] = 0.0;
  for (const RobotIds& ids : m.robot_ids) {
    for (int k = 0; k < 6; ++k) d->xfrc_applied[6 * ids.body + k] = 0.0;
  }

  const double vbx = d->qvel[m.ball_dof], vby = d->qvel[m.ball_dof + 1];

  if (s->ball_holder < 0) {
    int best = -1;
    double best_error = std::numeric_limits<double>::infinity();
    for (int i = 0; i < model.num_robots(); ++i) {
      const RobotDevices& dev = s->robots[static_cast<std::size_t>(i)];
      if (!dev.handler_engaged || dev.drum_rad_s <= 0.0) continue;
      if (d->time < s->no_grab_until && (s->no_grab_robot < 0 || s->no_grab_robot == i)) continue;
      const RobotFrame f = FrameOf(m, *d, i);
      double bx, by, bz;
      BallInRobot(m, *d, f, &bx, &by, &bz);
      if (bx < hold - 0.03 || bx > hold + 0.05 || std::abs(by) > 0.07 || bz > rb + 0.03) continue;
      const double hvx = f.vx - f.wz * (f.s * hold), hvy = f.vy + f.wz * (f.c * hold);
      if (std::hypot(vbx - hvx, vby - hvy) > 1.5) continue;  // too fast to trap
      // Two mouths at the ball in one step: the one it sits best in traps it
      // (not the lower robot index, which is always the same team).
      const double error = std::hypot(bx - hold, by);
      if (error < best_error) {
        best_error = error;
        best = i;
      }
    }
    if (best >= 0) {
      s->ball_holder = best;
      s->Record(WorldEvent::Kind::kGrab, best);
    }
  }
  if (s->ball_holder < 0) return;

  const int i = s->ball_holder;
  const RobotFrame f = FrameOf(m, *d, i);
  const double px = f.x + f.c * hold, py = f.y + f.s * hold;  // hold point
  const double hvx = f.vx - f.wz * (f.s * hold), hvy = f.vy + f.wz * (f.c * hold);
  const double ex = px - d->qpos[m.ball_qpos], ey = py - d->qpos[m.ball_qpos + 1];
  if (std::hypot(ex, ey) > spec.handler_lose_distance || d->qpos[m.ball_qpos + 2] > rb + 0.05) {
    s->ball_holder = -1;
    s->no_grab_robot = i;
    s->no_grab_until = d->time + kNoGrabAfterLoss;
    s->Record(WorldEvent::Kind::kLost, i);
    return;
  }
  double ax = kHoldStiffness * ex + kHoldDamping * (hvx - vbx);
  double ay = kHoldStiffness * ey + kHoldDamping * (hvy - vby);
  const double a = std::hypot(ax, ay);
  if (a > spec.handler_max_accel) {
    ax *= spec.handler_max_accel / a;
    ay *= spec.handler_max_accel / a;
  }
  // The drum also sets the ball's spin: it rolls with the robot instead of
  // fighting the floor's friction.
  mjtNum world_w[3] = {-d->qvel[m.ball_dof + 1] / rb, d->qvel[m.ball_dof] / rb, 0.0};
  mjtNum local_w[3];
  mju_rotVecMatT(local_w, world_w, d->xmat + 9 * m.ball_body);
  for (int k = 0; k < 3; ++k) d->qvel[m.ball_dof + 3 + k] = local_w[k];
  const double fx = mass * ax, fy = mass * ay;
  d->xfrc_applied[6 * m.ball_body] += fx;
  d->xfrc_applied[6 * m.ball_body + 1] += fy;
  // The drum pushes back on the robot at the hold point.
  const int body = m.robot_ids[static_cast<std::size_t>(i)].body;
  const double rx = px - d->xipos[3 * body], ry = py - d->xipos[3 * body + 1];
  d->xfrc_applied[6 * body] -= fx;
  d->xfrc_applied[6 * body + 1] -= fy;
  d->xfrc_applied[6 * body + 5] -= rx * fy - ry * fx;
}

}  // namespace internal
}  // namespace petrel::sim
