// simworld: the simulated MSL world as a service on the bus, or its benchmark.
//
//   simworld [--domain 0] [--per-team 5] [--camera synthetic] [--rtf 1] [--seconds 0]
//            [--lockstep [--lockstep-slack S] [--lockstep-wait-s S]]
//            [--security DIR [--identity simulator]]
//   simworld --bench --robots 10 --seconds 20 --camera none|synthetic|rendered
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "petrel/atlas/camera_model.h"
#include "petrel/atlas/vision.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/log.h"
#include "petrel/services/shutdown_signal.h"
#include "sim_to_atlas.h"
#include "start_poses.h"
#include "team_frame.h"
#include "world_server.h"

namespace {

using petrel::simworld::CameraMode;
using petrel::simworld::WorldServer;
using petrel::simworld::WorldServerConfig;
namespace sim = petrel::sim;
namespace atlas = petrel::atlas;
namespace wisdom = petrel::wisdom;
using petrel::simworld::ToTeamFrame;

// Teams for n robots: up to five cyan, the rest magenta, in kick-off formation.
sim::WorldSpec SpecFor(int robots) {
  sim::WorldSpec spec = sim::WorldSpec::Match(5);
  const int cyan = std::min(robots, 5);
  spec.teams[0].start_poses.resize(static_cast<std::size_t>(cyan));
  spec.teams[1].start_poses.resize(static_cast<std::size_t>(robots - cyan));
  if (robots - cyan == 0) spec.teams.pop_back();
  return spec;
}

// Physics, publishing and cameras at full speed with robots driving about;
// prints one JSON line.
int Bench(WorldServerConfig config, double seconds, int robots) {
  std::unique_ptr<atlas::Vision> vision;
  std::size_t j_detections = 0;
  double detect_s = 0.0;
  std::uint64_t detected = 0;
  WorldServer world(config);
  if (config.camera == CameraMode::kRendered) {
    vision = std::make_unique<atlas::Vision>(std::make_shared<atlas::PanoramicCameraModel>(
        petrel::simworld::CameraParamsOf(config.spec.robot.camera)));
    world.set_frame_hook([&](int, const petrel::wisdom::CameraFrame& f) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto d = vision->Detect(f);
      detect_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++detected;
      j_detections += d.detections.size();
    });
  }
  std::mt19937_64 rng(config.spec.seed);
  std::uniform_real_distribution<double> wheel(-40.0, 40.0);
  const double dt = world.model().timestep();
  const int steps = static_cast<int>(std::lround(seconds / dt));
  const auto wall0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    if (s % static_cast<int>(std::lround(0.5 / dt)) == 0) {
      // New random set points every half second; the ball gets a push every 2 s.
      for (int i = 0; i < robots; ++i) {
        sim::SetWheelVelocities(world.model(), i, {wheel(rng), wheel(rng), wheel(rng)},
                                &world.state());
      }
      if (s % static_cast<int>(std::lround(2.0 / dt)) == 0) {
        sim::PlaceBall(world.model(), {wheel(rng) / 8.0, wheel(rng) / 10.0},
                       {wheel(rng) / 10.0, wheel(rng) / 10.0}, &world.state());
      }
    }
    world.Step();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const auto& st = world.stats();
  nlohmann::json j;
  j["robots"] = robots;
  j["seconds"] = seconds;
  j["dt"] = dt;
  j["camera"] = config.camera == CameraMode::kNone        ? "none"
                : config.camera == CameraMode::kSynthetic ? "synthetic"
                                                          : "rendered";
  j["real_time_factor"] = seconds / wall;
  j["step_us"] = 1e6 * st.physics_s / static_cast<double>(st.steps);
  j["io_us"] = 1e6 * st.io_s / static_cast<double>(st.steps);
  j["wall_s"] = wall;
  if (config.camera != CameraMode::kNone) {
    j["camera_hz"] = 1.0 / config.camera_period;
    j["width"] = config.spec.robot.camera.width;
    j["height"] = config.spec.robot.camera.height_px;
    j["frames"] = st.frames;
    const double synth_ms = st.frames ? 1e3 * st.frame_s / static_cast<double>(st.frames) : 0.0;
    const double detect_ms = detected ? 1e3 * detect_s / static_cast<double>(detected) : 0.0;
    j["frame_ms"] = synth_ms + detect_ms;
    if (config.camera == CameraMode::kRendered) {
      j["render_ms"] = synth_ms;
      j["detect_ms"] = detect_ms;
      j["detections_per_frame"] = detected ? static_cast<double>(j_detections) / detected : 0.0;
    }
  }
  std::cout << j.dump() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  petrel::services::ShutdownSignal shutdown;  // first: blocks SIGINT/SIGTERM for every thread
  petrel::services::InitLogging("simworld");
  CLI::App app{"simworld: the simulated MSL world (MuJoCo) serving robots' device topics"};
  petrel::services::AddLogOptions(&app);
  bool bench = false;
  int robots = 10;
  int per_team = -1;
  double seconds = 0.0;
  double rtf = 1.0;
  std::string camera = "synthetic";
  std::string transport = "loopback";
  int domain = 0;
  int width = 320, height = 240;
  double camera_hz = 0.0;
  double sensor_hz = 100.0;
  double dt = 0.005;
  std::uint64_t seed = 1;
  app.add_flag("--bench", bench,
               "run as fast as possible with random driving; print one JSON line");
  app.add_option("--robots", robots, "number of robots (1-10: up to 5 cyan, then magenta)")
      ->check(CLI::Range(0, 10));
  app.add_option("--per-team", per_team, "robots per team (overrides --robots)")
      ->check(CLI::Range(0, 5));
  app.add_option("--seconds", seconds, "sim seconds to run (0: forever; bench default 20)");
  app.add_option("--rtf", rtf, "real-time factor to pace to (0: as fast as possible)");
  bool lockstep = false;
  double lockstep_slack = 0.0, lockstep_wait_s = 60.0;
  app.add_flag("--lockstep", lockstep,
               "step past a clock tick only when every robot is done with it (SimTickDone)");
  app.add_option("--lockstep-slack", lockstep_slack,
                 "sim seconds the world may run ahead of the last tick every robot is done with")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--lockstep-wait-s", lockstep_wait_s,
                 "real seconds to wait for a robot that has not answered yet")
      ->check(CLI::Range(0.0, 3600.0));
  std::vector<std::string> lockstep_teams;
  app.add_option("--lockstep-team", lockstep_teams,
                 "wait only for this team's robots (repeatable; default every team): the "
                 "others' bodies stand without a process");
  app.add_option("--camera", camera, "none, synthetic or rendered");
  app.add_option("--camera-hz", camera_hz, "camera rate (default 30 synthetic, 10 rendered)");
  app.add_option("--sensor-hz", sensor_hz,
                 "encoders, gyro and the clock per second (a real motor board streams 100)")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--width", width, "rendered image width (4 panels, 2 x 2)");
  app.add_option("--height", height, "rendered image height");
  app.add_option("--dt", dt, "physics timestep [s]");
  app.add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  app.add_option("--transport", transport,
                 "loopback, shm, udp-loopback, udp (every interface), network or profile")
      ->check(CLI::IsMember(petrel::services::TransportNames()));
  app.add_option("--seed", seed, "seed of every noise source");
  std::string security, identity;
  petrel::services::AddSecurityOptions(&app, &security, &identity, "simulator");
  std::vector<double> ball_at;
  app.add_option("--ball", ball_at,
                 "where the ball starts, X,Y in the world frame [m] (default 0,0)")
      ->delimiter(',')
      ->expected(2);
  std::string start_poses;
  app.add_option("--start-poses", start_poses,
                 "where robots start: JSON lines as --print-start-poses writes them (team, robot, "
                 "pose in the team's field frame); robots not named keep the kick-off formation")
      ->check(CLI::ExistingFile);
  bool print_start_poses = false;
  app.add_flag("--print-start-poses", print_start_poses,
               "print where every robot starts (JSON lines, its team's field frame) and exit");
  CLI11_PARSE(app, argc, argv);

  try {
    WorldServerConfig config;
    if (per_team >= 0) robots = 2 * per_team;
    config.spec = per_team >= 0 ? sim::WorldSpec::Match(per_team) : SpecFor(robots);
    config.spec.timestep = dt;
    if (!ball_at.empty()) {
      const double half_x = config.spec.field.length / 2.0, half_y = config.spec.field.width / 2.0;
      if (std::abs(ball_at[0]) > half_x || std::abs(ball_at[1]) > half_y) {
        spdlog::error("--ball {},{} is off the field (expected |x| <= {}, |y| <= {})", ball_at[0],
                      ball_at[1], half_x, half_y);
        return 2;
      }
      config.spec.ball_start = {ball_at[0], ball_at[1]};
    }
    config.spec.seed = seed;
    if (!start_poses.empty()) {
      try {
        petrel::simworld::ApplyStartPoses(start_poses, &config.spec);
      } catch (const std::runtime_error& e) {
        spdlog::error("--start-poses {}", e.what());
        return 2;
      }
    }
    config.spec.robot.camera.width = width;
    config.spec.robot.camera.height_px = height;
    config.camera = petrel::simworld::ParseCameraMode(camera);
    config.sensor_period = 1.0 / sensor_hz;
    config.camera_period =
        1.0 / (camera_hz > 0 ? camera_hz : (config.camera == CameraMode::kRendered ? 10.0 : 30.0));
    config.lockstep = lockstep;
    config.lockstep_slack = lockstep_slack;
    config.lockstep_wait_s = lockstep_wait_s;
    config.lockstep_teams = lockstep_teams;
    config.participant.domain_id = domain;
    config.participant.transport = petrel::services::ParseTransport(transport);
    config.participant.name = "petrel/simworld";
    config.participant.security =
        petrel::services::ToSecurityConfig(security, identity, "simulator");
    if (const std::string w = petrel::services::SecurityTransportWarning(config.participant);
        !w.empty()) {
      spdlog::warn("{}", w);
    }
    if (bench) return Bench(config, seconds > 0 ? seconds : 20.0, robots);
    if (print_start_poses) {
      for (std::size_t t = 0; t < config.spec.teams.size(); ++t) {
        const sim::TeamSpec& team = config.spec.teams[t];
        for (std::size_t n = 0; n < team.start_poses.size(); ++n) {
          const wisdom::Pose2D p = ToTeamFrame(team.start_poses[n], static_cast<int>(t));
          std::cout << nlohmann::json{{"team", team.name},
                                      {"robot", n},
                                      {"pose", nlohmann::json::array({p.x, p.y, p.theta})}}
                           .dump()
                    << std::endl;
        }
      }
      return 0;
    }

    WorldServer world(config);
    spdlog::info("{} robots, dt {} s, camera {}, domain {}, rtf {}{}", world.model().num_robots(),
                 dt, camera, domain, rtf, lockstep ? ", lockstep" : "");
    const auto started = std::chrono::steady_clock::now();
    // The ball moves by physics and by the referee's BallPlacement only
    // (petrel-referee puts it on each set piece's spot). Run in slices, for
    // the signal and the progress line (every 5 s of wall time, and every
    // tenth of --seconds when it is given: sim time done, the time left).
    const double slice = 0.25;
    petrel::services::Progress progress(
        "sim ms", seconds > 0.0 ? static_cast<std::uint64_t>(std::llround(1e3 * seconds)) : 0);
    for (double done = 0.0; seconds <= 0.0 || done < seconds - 1e-9; done += slice) {
      world.Run(seconds > 0.0 ? std::min(slice, seconds - done) : slice, rtf);
      if (shutdown.Requested()) break;  // SIGINT / SIGTERM: end cleanly, with the summary
      const auto& st = world.stats();
      char detail[64];
      std::snprintf(detail, sizeof detail, "step %.1f us, %llu frames",
                    st.steps ? 1e6 * st.physics_s / static_cast<double>(st.steps) : 0.0,
                    static_cast<unsigned long long>(st.frames));
      progress.Update(static_cast<std::uint64_t>(std::llround(1e3 * world.time())), detail);
    }
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const double cpu_s = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const sim::BallTruth ball = sim::GetBallTruth(world.model(), world.state());
    std::cout << nlohmann::json{{"event", "summary"},
                                {"t_s", world.time()},
                                {"cpu_s", cpu_s},
                                {"wall_s", wall_s},
                                {"real_time_factor", wall_s > 0 ? world.time() / wall_s : 0.0},
                                {"rtf_target", rtf},
                                {"lockstep", lockstep},
                                {"gate_wait_s", world.stats().gate_wait_s},
                                {"gate_skipped", world.stats().gate_skipped},
                                {"robots_gone_t_s", world.stats().robots_gone_t_s},
                                {"robots_gone_wall_s", world.stats().robots_gone_wall_s},
                                {"ball_placements", world.stats().ball_placements},
                                {"placements_refused", world.stats().placements_refused},
                                {"ball",
                                 nlohmann::json::array({ball.position[0], ball.position[1]})}}
                     .dump()
              << std::endl;
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
