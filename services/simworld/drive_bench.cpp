// sim_drive_bench: one robot drives a tour of the field for a minute while the
// ball is rolled about near it; compares its self-localization and its ball
// filter with the world's ground truth. Prints one JSON line.
//
//   sim_drive_bench --seconds 60 --camera synthetic|rendered [--width 320 --height 240]
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "lockstep_harness.h"
#include "petrel/services/log.h"

namespace {

using namespace petrel;

struct Errors {
  std::vector<double> values;
  void Add(double v) { values.push_back(v); }
  nlohmann::json Summary() {
    nlohmann::json j;
    if (values.empty()) return j;
    std::sort(values.begin(), values.end());
    double sum = 0, sum2 = 0;
    for (const double v : values) {
      sum += v;
      sum2 += v * v;
    }
    const double n = static_cast<double>(values.size());
    j["mean"] = sum / n;
    j["rms"] = std::sqrt(sum2 / n);
    j["p95"] = values[static_cast<std::size_t>(0.95 * (n - 1))];
    j["max"] = values.back();
    j["samples"] = values.size();
    return j;
  }
};

}  // namespace

int main(int argc, char** argv) {
  petrel::services::InitLogging("sim_drive_bench");
  CLI::App app{"Localization and ball tracking of a driving robot against ground truth"};
  petrel::services::AddLogOptions(&app);
  double seconds = 60.0;
  std::string camera = "synthetic";
  int width = 320, height = 240;
  double camera_hz = 0.0;
  int domain = 130;
  std::uint64_t seed = 1;
  int obstacles = 0;
  app.add_option("--obstacles", obstacles, "standing opponents on the way (0-5)")
      ->check(CLI::Range(0, 5));
  app.add_option("--seconds", seconds, "sim seconds to drive");
  app.add_option("--camera", camera, "synthetic or rendered");
  app.add_option("--camera-hz", camera_hz, "camera rate (default 30 synthetic, 10 rendered)");
  app.add_option("--width", width, "rendered image width");
  app.add_option("--height", height, "rendered image height");
  app.add_option("--domain", domain, "DDS domain (loopback)");
  app.add_option("--seed", seed, "noise seed");
  CLI11_PARSE(app, argc, argv);

  simworld::WorldServerConfig config;
  config.spec = sim::WorldSpec::Match(0);
  config.spec.teams[0].start_poses = {{-6.0, -3.0, 0.0}};
  // Opponents standing near the tour (they hide lines and the ball, and are driven around).
  const std::vector<wisdom::Pose2D> standing = {
      {-3.5, 1.0, 0.0}, {0.5, -1.5, 1.0}, {4.5, 0.0, 2.0}, {-2.5, -3.5, 0.0}, {2.0, 3.0, -1.0}};
  config.spec.teams[1].start_poses.assign(standing.begin(), standing.begin() + obstacles);
  if (obstacles == 0) config.spec.teams.resize(1);
  config.spec.seed = seed;
  config.spec.robot.camera.width = width;
  config.spec.robot.camera.height_px = height;
  config.camera = simworld::ParseCameraMode(camera);
  if (config.camera == simworld::CameraMode::kNone) {
    spdlog::error("needs a camera (synthetic or rendered)");
    return 2;
  }
  config.camera_period =
      1.0 / (camera_hz > 0 ? camera_hz
                           : (config.camera == simworld::CameraMode::kRendered ? 10.0 : 30.0));
  config.participant.domain_id = domain;
  config.participant.transport = comms::Transport::kLoopback;
  simworld::LockstepHarness h(config);
  robot::Robot& robot = h.robot(0);
  const atlas::Body& body = robot.body();

  // A tour through both halves, turning as it goes.
  const std::vector<wisdom::Pose2D> tour = {{-2.0, 3.5, 1.5}, {3.0, -3.0, -1.0}, {6.0, 3.0, 3.0},
                                            {0.0, 0.5, -2.0}, {-5.0, -4.0, 0.5}, {-6.5, 2.0, 2.5}};
  std::size_t next = 0;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Errors pos, heading, ball, ball_speed;
  int ball_visible = 0, ticks = 0, waypoints = 0;
  double driven = 0.0, closest = 1e9;
  wisdom::Pose2D previous = h.TruePose(0);
  double last_place = -10.0;
  robot.Command("Move2Pose",
                {{"x", tour[0].x}, {"y", tour[0].y}, {"theta", tour[0].theta}, {"max_speed", 2.5}});
  const double dt = 0.02;
  while (h.world().time() < seconds) {
    const double t = h.world().time();
    if (t - last_place > 5.0) {
      // Roll the ball past the robot: 1.5-3 m ahead-ish, 0-2 m/s.
      const wisdom::Pose2D p = h.TruePose(0);
      const double a = p.theta + 0.8 * u(rng);
      const double r = 2.25 + 0.75 * u(rng);
      wisdom::Vec2 b{p.x + r * std::cos(a), p.y + r * std::sin(a)};
      b.x = std::clamp(b.x, -8.5, 8.5);
      b.y = std::clamp(b.y, -5.5, 5.5);
      h.PlaceBall(b, {1.0 * u(rng), 1.0 * u(rng)});
      last_place = t;
    }
    h.Advance(dt);
    ++ticks;
    if (body.last_command().motion == atlas::MotionKind::kNavigate &&
        wisdom::Distance(body.pose().position(), tour[next].position()) < 0.3) {
      next = (next + 1) % tour.size();
      ++waypoints;
      robot.Command("Move2Pose", {{"x", tour[next].x},
                                  {"y", tour[next].y},
                                  {"theta", tour[next].theta},
                                  {"max_speed", 2.5}});
    }
    const wisdom::Pose2D truth = h.TruePose(0);
    driven += wisdom::Distance(truth.position(), previous.position());
    for (int i = 1; i < h.num_robots(); ++i) {  // world frame for both
      const auto a = sim::GetRobotTruth(h.world().model(), h.world().state(), 0).pose.position();
      const auto b = sim::GetRobotTruth(h.world().model(), h.world().state(), i).pose.position();
      closest = std::min(closest, wisdom::Distance(a, b));
    }
    previous = truth;
    const wisdom::Pose2D est = body.pose();
    pos.Add(wisdom::Distance(truth.position(), est.position()));
    heading.Add(std::abs(wisdom::WrapAngle(truth.theta - est.theta)));
    const wisdom::BallEstimate b = body.ball_filter().Estimate(wisdom::Seconds(h.world().time()));
    if (b.visible && h.world().time() - last_place > 0.5) {
      ++ball_visible;
      ball.Add(wisdom::Distance(b.position, h.TrueBall(0)));
      const sim::BallTruth bt = sim::GetBallTruth(h.world().model(), h.world().state());
      ball_speed.Add(wisdom::Distance(b.velocity, {bt.velocity[0], bt.velocity[1]}));
    }
  }
  nlohmann::json j;
  j["seconds"] = seconds;
  j["obstacles"] = obstacles;
  j["camera"] = camera;
  j["camera_hz"] = 1.0 / config.camera_period;
  if (config.camera == simworld::CameraMode::kRendered) {
    j["width"] = width;
    j["height"] = height;
  }
  j["position_error_m"] = pos.Summary();
  j["heading_error_rad"] = heading.Summary();
  j["ball_position_error_m"] = ball.Summary();
  j["ball_velocity_error_mps"] = ball_speed.Summary();
  j["distance_driven_m"] = driven;
  if (obstacles > 0) j["closest_opponent_m"] = closest;
  j["waypoints_reached"] = waypoints;
  j["ball_visible_fraction"] = static_cast<double>(ball_visible) / ticks;
  j["odometry_only_final_error_m"] =
      wisdom::Distance(body.odometry().pose().position(), h.TruePose(0).position());
  std::cout << j.dump() << std::endl;
  return 0;
}
