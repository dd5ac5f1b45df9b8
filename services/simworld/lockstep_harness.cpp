#include "lockstep_harness.h"

#include <cmath>
#include <stdexcept>

#include "petrel/atlas/vision_detection_source.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::simworld {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

atlas::BodyConfig BodyConfigOf(const sim::WorldSpec& spec, const sim::RobotHandle& robot) {
  const sim::RobotSpec& r = spec.robot;
  atlas::BodyConfig c;
  c.team = robot.team;
  c.robot = robot.number;
  c.field = spec.field;
  c.base.wheel_radius = r.wheel_radius;
  c.base.wheel_base = r.wheel_base;
  for (std::size_t i = 0; i < 3; ++i) c.base.wheel_angles_deg[i] = r.wheel_angles_deg[i];
  c.base.max_wheel_rad_s = r.max_wheel_rad_s;
  c.odometry.ticks_per_wheel_rad = r.ticks_per_wheel_rad();
  c.navigator.robot_radius = r.body_radius;
  c.hold_distance = r.hold_distance(spec.ball.radius);
  c.kick_max_speed = r.kick_max_speed;
  const wisdom::Pose2D& start = spec.teams[static_cast<std::size_t>(robot.team_index)]
                                    .start_poses[static_cast<std::size_t>(robot.number)];
  c.start_pose = ToTeamFrame(start, robot.team_index);
  return c;
}

struct LockstepHarness::Robot {
  int team_index = 0;
  std::unique_ptr<comms::Participant> participant;
  std::unique_ptr<atlas::DdsDevices> devices;
  std::unique_ptr<atlas::Vision> vision;
  std::unique_ptr<atlas::VisionDetectionSource> vision_source;
  std::unique_ptr<robot::Robot> robot;
};

LockstepHarness::LockstepHarness(const WorldServerConfig& config, const LockstepOptions& options)
    : options_(options) {
  world_ = std::make_unique<WorldServer>(config);
  const sim::Model& model = world_->model();
  for (std::size_t t = 0; t < config.spec.teams.size(); ++t) {
    networks_.push_back(std::make_unique<robot::LocalTeamNetwork>(options.network, &clock_));
  }
  for (int i = 0; i < model.num_robots(); ++i) {
    const sim::RobotHandle& h = model.robot(i);
    auto r = std::make_unique<Robot>();
    r->team_index = h.team_index;
    comms::ParticipantConfig pc = config.participant;
    pc.team = h.team;
    pc.robot = h.number;
    pc.name = "petrel/" + h.team + "/" + std::to_string(h.number) + "/atlas";
    r->participant = comms::Participant::Create(pc);
    r->devices = std::make_unique<atlas::DdsDevices>(*r->participant, atlas::DeviceAddress{});
    atlas::DetectionSource* camera = &r->devices->detections;
    if (config.camera == CameraMode::kRendered) {
      r->vision = std::make_unique<atlas::Vision>(
          std::make_shared<atlas::PanoramicCameraModel>(CameraParamsOf(config.spec.robot.camera)));
      r->vision_source =
          std::make_unique<atlas::VisionDetectionSource>(r->devices->camera, *r->vision);
      camera = r->vision_source.get();
    }
    atlas::RobotDevices d;
    d.motors = &r->devices->motors;
    d.kicker = &r->devices->kicker;
    d.ball_handler = &r->devices->ball_handler;
    d.encoders = &r->devices->odometry;
    d.gyro = &r->devices->odometry;
    d.battery = &r->devices->odometry;
    d.camera = camera;
    robot::RobotSetup setup;
    setup.body = BodyConfigOf(config.spec, h);
    setup.world.team = h.team;
    setup.world.robot = h.number;
    setup.world.field = config.spec.field;
    setup.world.goalkeeper = options.goalkeeper;
    const auto& team = config.spec.teams[static_cast<std::size_t>(h.team_index)];
    setup.world.team_size = static_cast<int>(team.start_poses.size());
    for (std::size_t k = 0; k < team.start_poses.size(); ++k) {
      setup.world.start_positions[static_cast<int>(k)] =
          ToTeamFrame(team.start_poses[k], h.team_index);
    }
    if (!options.nets.empty()) {
      setup.manifest =
          options.nets + (h.number == options.goalkeeper ? "/keeper.yaml" : "/robot.yaml");
    }
    r->robot = std::make_unique<robot::Robot>(
        std::move(setup), d, networks_[static_cast<std::size_t>(h.team_index)]->Endpoint(h.number),
        &clock_);
    robots_.push_back(std::move(r));
  }
  // Discovery, both ways: a reader takes samples only from writers it matched.
  const auto timeout = std::chrono::seconds(10);
  bool ok = world_->WaitForRobots(timeout);
  for (const auto& r : robots_) {
    ok = ok && r->devices->odometry.reader().WaitForWriters(1, timeout) &&
         r->devices->motors.writer().WaitForReaders(1, timeout) &&
         r->devices->kicker.writer().WaitForReaders(1, timeout) &&
         r->devices->ball_handler.writer().WaitForReaders(1, timeout);
    if (config.camera == CameraMode::kRendered) {
      ok = ok && r->devices->camera.reader().WaitForWriters(1, timeout);
    } else if (config.camera == CameraMode::kSynthetic) {
      ok = ok && r->devices->detections.reader().WaitForWriters(1, timeout);
    }
  }
  if (!ok) throw std::runtime_error("LockstepHarness: DDS endpoints did not match within 10 s");
}

LockstepHarness::~LockstepHarness() = default;

robot::Robot& LockstepHarness::robot(int index) {
  return *robots_.at(static_cast<std::size_t>(index))->robot;
}

void LockstepHarness::Referee(const wisdom::RefereeCommand& command) {
  for (auto& n : networks_) n->Referee(command);
}

int LockstepHarness::IndexOf(int team_index, int number) const {
  const sim::Model& m = world_->model();
  return m.FindRobot(m.spec().teams.at(static_cast<std::size_t>(team_index)).name, number);
}

wisdom::Pose2D LockstepHarness::TruePose(int index) const {
  const sim::RobotTruth t = sim::GetRobotTruth(world_->model(), world_->state(), index);
  return ToTeamFrame(t.pose, robots_.at(static_cast<std::size_t>(index))->team_index);
}

wisdom::Vec2 LockstepHarness::TrueBall(int index) const {
  const sim::BallTruth b = sim::GetBallTruth(world_->model(), world_->state());
  const wisdom::Pose2D p = ToTeamFrame({b.position[0], b.position[1], 0.0},
                                       robots_.at(static_cast<std::size_t>(index))->team_index);
  return p.position();
}

void LockstepHarness::PlaceRobot(int index, const wisdom::Pose2D& pose) {
  const int team = robots_.at(static_cast<std::size_t>(index))->team_index;
  sim::PlaceRobot(world_->model(), index, ToTeamFrame(pose, team), &world_->state());
  robots_[static_cast<std::size_t>(index)]->robot->mutable_body()->ResetPose(pose);
}

void LockstepHarness::PlaceBall(const wisdom::Vec2& p, const wisdom::Vec2& v, int frame_of) {
  const int team = robots_.at(static_cast<std::size_t>(frame_of))->team_index;
  const wisdom::Pose2D wp = ToTeamFrame({p.x, p.y, 0.0}, team);
  const wisdom::Pose2D wv = ToTeamFrame({v.x, v.y, 0.0}, team);
  sim::PlaceBall(world_->model(), wp.position(), wv.position(), &world_->state());
}

void LockstepHarness::Advance(double seconds) {
  const double end = world_->time() + seconds;
  while (world_->time() + 1e-9 < end) {
    world_->Step();
    if (world_->time() + 1e-9 < next_control_) continue;
    next_control_ += options_.control_period;
    const wisdom::Time now = wisdom::Seconds(world_->time());
    clock_.Set(now);
    for (const auto& r : robots_) r->robot->Tick(now);
  }
}

bool LockstepHarness::AdvanceUntil(const std::function<bool()>& done, double timeout) {
  const double end = world_->time() + timeout;
  while (world_->time() < end) {
    if (done()) return true;
    Advance(options_.control_period);
  }
  return done();
}

}  // namespace petrel::simworld
