#include "petrel/sim/simulation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "state_impl.h"

namespace petrel::sim {
namespace internal {

State::Impl& Checked(const Model& model, State* state) {
  if (state == nullptr) throw std::invalid_argument("sim: state is null");
  State::Impl& s = state->impl();
  if (s.model != &model) throw std::invalid_argument("sim: the state was made from another model");
  return s;
}

const State::Impl& Checked(const Model& model, const State& state) {
  const State::Impl& s = state.impl();
  if (s.model != &model) throw std::invalid_argument("sim: the state was made from another model");
  return s;
}

void CheckRobot(const Model& model, int robot) {
  if (robot < 0 || robot >= model.num_robots()) {
    throw std::out_of_range("sim: robot index " + std::to_string(robot) + " is not in [0, " +
                            std::to_string(model.num_robots()) + ")");
  }
}

Eigen::Matrix3d WheelJacobian(const RobotSpec& spec) {
  constexpr double kPi = 3.14159265358979323846;
  Eigen::Matrix3d j;
  for (int i = 0; i < 3; ++i) {
    const double a = spec.wheel_angles_deg[i] * kPi / 180.0;
    j.row(i) << -std::sin(a), std::cos(a), spec.wheel_base;
  }
  return j;
}

Eigen::Vector3d BodyTwist(const Model::Impl& m, const mjData& d, int robot) {
  const RobotIds& ids = m.robot_ids[static_cast<std::size_t>(robot)];
  const double yaw = d.qpos[ids.qpos_x + 2];
  const double vx = d.qvel[ids.dof_x], vy = d.qvel[ids.dof_x + 1];
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * vx + s * vy, -s * vx + c * vy, d.qvel[ids.dof_x + 2]};
}

}  // namespace internal

using internal::Checked;
using internal::CheckRobot;

State::State(const Model& model) : impl_(std::make_unique<Impl>()) {
  impl_->model = &model;
  impl_->data.reset(mj_makeData(model.impl().mj.get()));
  if (!impl_->data) throw std::runtime_error("sim: MuJoCo could not allocate the world's data");
  impl_->robots.resize(static_cast<std::size_t>(model.num_robots()));
  Reset(model, this);
}

State::~State() = default;
double State::time() const {
  return impl_->data->time;
}
std::uint64_t State::step_count() const {
  return impl_->steps;
}
const std::vector<WorldEvent>& State::events() const {
  return impl_->events;
}

void Reset(const Model& model, State* state) {
  State::Impl& s = Checked(model, state);
  const Model::Impl& m = model.impl();
  mj_resetData(m.mj.get(), s.data.get());
  s.rng.seed(m.spec.seed);
  std::normal_distribution<double> bias(0.0, m.spec.robot.gyro_bias_stddev);
  // Batteries from a generator of their own: the noise sequences stay as they were.
  std::mt19937_64 battery_rng(m.spec.seed ^ 0xBA77E41ull);
  std::uniform_real_distribution<double> charge(
      std::clamp(m.spec.robot.battery_start_min, 0.0, 100.0) / 100.0, 1.0);
  const double full_j = m.spec.robot.battery_capacity_wh * 3600.0;
  for (int i = 0; i < model.num_robots(); ++i) {
    const RobotHandle& h = model.robot(i);
    const wisdom::Pose2D& p = m.spec.teams[static_cast<std::size_t>(h.team_index)]
                                  .start_poses[static_cast<std::size_t>(h.number)];
    const RobotIds& ids = m.robot_ids[static_cast<std::size_t>(i)];
    s.data->qpos[ids.qpos_x] = p.x;
    s.data->qpos[ids.qpos_x + 1] = p.y;
    s.data->qpos[ids.qpos_x + 2] = p.theta;
    s.robots[static_cast<std::size_t>(i)] = RobotDevices{};
    s.robots[static_cast<std::size_t>(i)].gyro_bias = bias(s.rng);
    s.robots[static_cast<std::size_t>(i)].battery_j = full_j * charge(battery_rng);
  }
  s.ball_holder = -1;
  s.no_grab_until = 0.0;
  s.no_grab_robot = -1;
  s.steps = 0;
  s.events.clear();
  PlaceBall(model, m.spec.ball_start, {0.0, 0.0}, state);
  mj_forward(m.mj.get(), s.data.get());
}

void Step(const Model& model, State* state) {
  State::Impl& s = Checked(model, state);
  const Model::Impl& m = model.impl();
  const mjModel* mm = m.mj.get();
  mjData* d = s.data.get();
  const RobotSpec& spec = m.spec.robot;
  const Eigen::Matrix3d jac = internal::WheelJacobian(spec);
  const Eigen::Matrix3d jac_inv = jac.inverse();

  // Motor boards: the twist the wheel set points ask for, as velocity targets.
  for (int i = 0; i < model.num_robots(); ++i) {
    const RobotDevices& dev = s.robots[static_cast<std::size_t>(i)];
    const RobotIds& ids = m.robot_ids[static_cast<std::size_t>(i)];
    Eigen::Vector3d surface;
    for (int w = 0; w < 3; ++w) {
      const double cmd = std::clamp(dev.wheel_command[static_cast<std::size_t>(w)],
                                    -spec.max_wheel_rad_s, spec.max_wheel_rad_s);
      surface[w] = cmd * spec.wheel_radius;
    }
    const Eigen::Vector3d twist = jac_inv * surface;
    const double yaw = d->qpos[ids.qpos_x + 2];
    const double c = std::cos(yaw), sn = std::sin(yaw);
    d->ctrl[ids.actuator_vx] = c * twist[0] - sn * twist[1];
    d->ctrl[ids.actuator_vx + 1] = sn * twist[0] + c * twist[1];
    d->ctrl[ids.actuator_vx + 2] = twist[2];
  }

  internal::UpdateBallHandlers(model, &s);
  // Air drag on the ball (the floor's rolling friction does most of the slowing).
  for (int k = 0; k < 3; ++k) {
    d->xfrc_applied[6 * m.ball_body + k] -= m.spec.ball.linear_damping * d->qvel[m.ball_dof + k];
  }

  mj_step(mm, d);

  // Batteries: the idle draw and the drive's work (actuator force times the
  // velocity of its joint, x, y and yaw).
  for (int i = 0; i < model.num_robots(); ++i) {
    RobotDevices& dev = s.robots[static_cast<std::size_t>(i)];
    const RobotIds& ids = m.robot_ids[static_cast<std::size_t>(i)];
    double work_w = 0.0;
    for (int k = 0; k < 3; ++k) {
      work_w += std::abs(d->actuator_force[ids.actuator_vx + k] * d->qvel[ids.dof_x + k]);
    }
    const double draw_w = spec.battery_idle_w + work_w / std::max(0.05, spec.drive_efficiency);
    dev.battery_j = std::max(0.0, dev.battery_j - draw_w * mm->opt.timestep);
  }

  // Encoders count the wheels' rotation, which follows the base's true motion
  // (wheels roll without slipping) with a little multiplicative slip noise.
  std::normal_distribution<double> slip(0.0, spec.encoder_slip_stddev);
  for (int i = 0; i < model.num_robots(); ++i) {
    RobotDevices& dev = s.robots[static_cast<std::size_t>(i)];
    const Eigen::Vector3d wheel = jac * internal::BodyTwist(m, *d, i) / spec.wheel_radius;
    for (int w = 0; w < 3; ++w) {
      dev.wheel_angle[static_cast<std::size_t>(w)] +=
          wheel[w] * mm->opt.timestep * (1.0 + slip(s.rng));
    }
  }
  ++s.steps;
}

void SetWheelVelocities(const Model& model, int robot, const std::array<double, 3>& wheel_rad_s,
                        State* state) {
  State::Impl& s = Checked(model, state);
  CheckRobot(model, robot);
  s.robots[static_cast<std::size_t>(robot)].wheel_command = wheel_rad_s;
}

void SetBallHandler(const Model& model, int robot, bool engaged, double drum_rad_s, State* state) {
  State::Impl& s = Checked(model, state);
  CheckRobot(model, robot);
  RobotDevices& dev = s.robots[static_cast<std::size_t>(robot)];
  dev.handler_engaged = engaged;
  dev.drum_rad_s = drum_rad_s;
  if (s.ball_holder == robot && !(engaged && drum_rad_s > 0.0)) {
    s.ball_holder = -1;
    s.Record(WorldEvent::Kind::kReleased, robot);
  }
}

void PlaceRobot(const Model& model, int robot, const wisdom::Pose2D& pose, State* state) {
  State::Impl& s = Checked(model, state);
  CheckRobot(model, robot);
  const RobotIds& ids = model.impl().robot_ids[static_cast<std::size_t>(robot)];
  s.data->qpos[ids.qpos_x] = pose.x;
  s.data->qpos[ids.qpos_x + 1] = pose.y;
  s.data->qpos[ids.qpos_x + 2] = pose.theta;
  for (int k = 0; k < 3; ++k) s.data->qvel[ids.dof_x + k] = 0.0;
  mj_forward(model.impl().mj.get(), s.data.get());
}

void PlaceBall(const Model& model, const wisdom::Vec2& position, const wisdom::Vec2& velocity,
               State* state) {
  State::Impl& s = Checked(model, state);
  const Model::Impl& m = model.impl();
  const double r = m.spec.ball.radius;
  mjtNum* q = s.data->qpos + m.ball_qpos;
  q[0] = position.x;
  q[1] = position.y;
  q[2] = r;
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
  mjtNum* v = s.data->qvel + m.ball_dof;
  v[0] = velocity.x;
  v[1] = velocity.y;
  v[2] = 0.0;
  // Rolling without slipping; the orientation is the identity, so local = world.
  v[3] = -velocity.y / r;
  v[4] = velocity.x / r;
  v[5] = 0.0;
  if (s.ball_holder >= 0) s.Record(WorldEvent::Kind::kReleased, s.ball_holder);
  s.ball_holder = -1;
  mj_forward(m.mj.get(), s.data.get());
}

RobotTruth GetRobotTruth(const Model& model, const State& state, int robot) {
  const State::Impl& s = Checked(model, state);
  CheckRobot(model, robot);
  const RobotIds& ids = model.impl().robot_ids[static_cast<std::size_t>(robot)];
  const mjData& d = *s.data;
  RobotTruth t;
  t.pose = {d.qpos[ids.qpos_x], d.qpos[ids.qpos_x + 1], wisdom::WrapAngle(d.qpos[ids.qpos_x + 2])};
  t.velocity = {d.qvel[ids.dof_x], d.qvel[ids.dof_x + 1]};
  t.angular_velocity = d.qvel[ids.dof_x + 2];
  return t;
}

BallTruth GetBallTruth(const Model& model, const State& state) {
  const State::Impl& s = Checked(model, state);
  const Model::Impl& m = model.impl();
  BallTruth b;
  for (int k = 0; k < 3; ++k) {
    b.position[static_cast<std::size_t>(k)] = s.data->qpos[m.ball_qpos + k];
    b.velocity[static_cast<std::size_t>(k)] = s.data->qvel[m.ball_dof + k];
  }
  b.held_by = s.ball_holder;
  return b;
}

std::array<std::int64_t, 3> ReadEncoders(const Model& model, const State& state, int robot) {
  const State::Impl& s = Checked(model, state);
  CheckRobot(model, robot);
  const double k = model.spec().robot.ticks_per_wheel_rad();
  std::array<std::int64_t, 3> ticks{};
  for (std::size_t w = 0; w < 3; ++w) {
    ticks[w] = static_cast<std::int64_t>(
        std::floor(s.robots[static_cast<std::size_t>(robot)].wheel_angle[w] * k));
  }
  return ticks;
}

double ReadBattery(const Model& model, const State& state, int robot) {
  const State::Impl& s = Checked(model, state);
  CheckRobot(model, robot);
  const double full_j = model.spec().robot.battery_capacity_wh * 3600.0;
  if (full_j <= 0.0) return 0.0;
  return std::clamp(100.0 * s.robots[static_cast<std::size_t>(robot)].battery_j / full_j, 0.0,
                    100.0);
}

double ReadGyro(const Model& model, int robot, State* state) {
  State::Impl& s = Checked(model, state);
  CheckRobot(model, robot);
  const RobotIds& ids = model.impl().robot_ids[static_cast<std::size_t>(robot)];
  std::normal_distribution<double> noise(0.0, model.spec().robot.gyro_noise_stddev);
  return s.data->qvel[ids.dof_x + 2] + s.robots[static_cast<std::size_t>(robot)].gyro_bias +
         noise(s.rng);
}

}  // namespace petrel::sim
