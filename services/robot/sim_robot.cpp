#include "sim_robot.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <vector>

#include "petrel/atlas/action_library.h"
#include "petrel/atlas/dds_devices.h"
#include "petrel/atlas/robot_runtime.h"
#include "petrel/comms/team_bus.h"
#include "petrel/robot/robot_core.h"
#include "petrel/robot/team_inputs.h"
#include "petrel/wisdom/commitment.h"

namespace petrel::services {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

// What the robot did over the match, for its summary.
struct MatchRecord {
  std::map<std::string, double> role_s;      // sim seconds in each role
  std::map<std::string, double> behavior_s;  // ... in each main behaviour
  std::set<std::string> actions;             // every primitive action that ran
  std::map<std::string, int> action_starts;  // body actions started, by name
  int commitments = 0;                       // attempts that reached Committed
  int kicks = 0;                             // kick commands the body sent
  double has_ball_s = 0.0;
  int referee_commands = 0;
};

// The body's view of itself, as the world model takes it (role, behaviour and
// the synchronism flags are the decisions' business).
void CopyBodyState(const wisdom::WorldInfo& body, wisdom::WorldInfo* own) {
  own->pose = body.pose;
  own->pose_covariance = body.pose_covariance;
  own->velocity = body.velocity;
  own->angular_velocity = body.angular_velocity;
  own->motors_on = body.motors_on;
  own->running = body.running;
  own->kicker_operational = body.kicker_operational;
  own->has_ball = body.has_ball;
  own->ball = body.ball;
  own->obstacles = body.obstacles;
}

json PoseJson(const wisdom::Pose2D& p) {
  return json::array({p.x, p.y, p.theta});
}

// CPU time of this process so far (user + system) [s].
double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

int RunSimRobot(const SimRobotOptions& o, ShutdownSignal* shutdown) {
  const std::string who = o.bus.team + "/" + std::to_string(o.bus.robot);
  comms::TeamBus bus(ToParticipantConfig(o.bus, "petrel-robot/" + who));
  atlas::DdsDevices devices(bus.participant(), atlas::DeviceAddress{});
  atlas::SimClockFollower clock(bus.participant());

  atlas::ActionLibrary library;
  atlas::RegisterPrimitiveActions(&library);
  atlas::RobotConfig body_config;
  body_config.team = o.bus.team;
  body_config.robot = o.bus.robot;
  body_config.start_pose = o.start;
  atlas::RobotDevices d;
  d.motors = &devices.motors;
  d.kicker = &devices.kicker;
  d.ball_handler = &devices.ball_handler;
  d.encoders = &devices.encoders;
  d.gyro = &devices.gyro;
  d.camera = &devices.detections;
  atlas::RobotRuntime body(body_config, d, library);

  robot::RobotCoreConfig core_config;
  core_config.world.team = o.bus.team;
  core_config.world.robot = o.bus.robot;
  core_config.world.team_size = o.team_size;
  core_config.world.goalkeeper = o.goalkeeper;
  core_config.world.field = body_config.field;
  core_config.world.rules = body_config.rules;
  core_config.world.start_positions[o.bus.robot] = o.start;
  const bool keeper = o.bus.robot == o.goalkeeper;
  core_config.manifest = o.nets + (keeper ? "/keeper.yaml" : "/robot.yaml");
  for (const atlas::ActionManifest& m : library.manifests()) {
    core_config.external_actions.push_back(m.name);
  }
  robot::RobotCore core(core_config, &clock.clock());

  // Discovery (real time): the world's clock and this robot's devices.
  const auto wait = milliseconds(static_cast<int>(o.discovery_s * 1000));
  if (!clock.reader().WaitForWriters(1, wait) ||
      !devices.encoders.reader().WaitForWriters(1, wait) ||
      !devices.gyro.reader().WaitForWriters(1, wait) ||
      !devices.motors.writer().WaitForReaders(1, wait)) {
    std::cerr << "petrel-robot " << who << ": no simulated world serves this robot on domain "
              << o.bus.domain << " (start simworld with this team and robot)\n";
    return 3;
  }

  MatchRecord record;
  const double cpu_at_start = CpuSeconds();
  const auto wall_at_start = std::chrono::steady_clock::now();
  std::uint64_t ticks = 0;
  std::set<int> heard;
  std::vector<wisdom::WorldInfo> infos;
  std::vector<wisdom::CommitmentMessage> messages;
  std::vector<wisdom::RefereeCommand> commands;
  atlas::TeamInputs inputs;
  std::string action;
  bool game_over = false;
  bool was_committed = false;
  const wisdom::Duration period = wisdom::Seconds(1.0 / o.control_hz);
  std::optional<wisdom::Time> begin;
  wisdom::Time next_tick{0}, next_report{0}, last_tick{0};
  std::string stop_reason = "shutdown";
  while (!shutdown->Requested()) {
    if (!clock.reader().WaitForData(milliseconds(5000))) {
      stop_reason = "the world's clock stopped";
      break;
    }
    if (!clock.Update()) continue;
    const wisdom::Time now = clock.clock().Now();
    if (!begin) {
      begin = now;
      next_tick = now;
      next_report = now;
    }
    if (now < next_tick) continue;
    next_tick = std::max(next_tick + period, now);
    const double dt = begin && last_tick.count() ? wisdom::ToSeconds(now - last_tick) : 0.0;
    last_tick = now;

    // Inputs, as they arrived.
    infos.clear();
    bus.TakeWorldInfo(&infos);
    for (const wisdom::WorldInfo& w : infos) {
      heard.insert(w.robot);
      core.OnWorldInfo(w);
    }
    commands.clear();
    bus.TakeRefereeCommands(&commands);
    for (const wisdom::RefereeCommand& c : commands) {
      core.OnRefereeCommand(c);
      ++record.referee_commands;
      game_over |= c.command == wisdom::RefereeCommandKind::kEndGame ||
                   c.command == wisdom::RefereeCommandKind::kGameOver;
    }
    messages.clear();
    bus.TakeCommitments(&messages);
    for (const wisdom::CommitmentMessage& m : messages) core.OnCommitmentMessage(m);

    // The body senses and runs the action the nets chose last tick; the nets
    // decide on what it sensed; the team hears of it.
    ++ticks;
    body.Tick(now, inputs);
    record.kicks += body.last_output().kick.has_value();
    CopyBodyState(body.world_info(), core.mutable_own());
    const robot::RobotTick tick = core.Tick();
    const std::string next = tick.external.empty() ? std::string() : tick.external.front();
    if (next != action) {
      if (next.empty()) {
        body.ClearAction();
      } else {
        body.SetAction(next);
        ++record.action_starts[next];
      }
      action = next;
    }
    inputs = robot::TeamInputsOf(core.world(), tick);
    bus.Publish(tick.world_info);
    for (const wisdom::CommitmentMessage& m : tick.messages) bus.Publish(m);

    record.role_s[tick.role] += dt;
    record.behavior_s[tick.behavior] += dt;
    for (const robot::MarkedAction& a : tick.actions) record.actions.insert(a.name);
    record.has_ball_s += tick.world_info.has_ball ? dt : 0.0;
    const bool committed = core.world().commitment().committed();
    record.commitments += committed && !was_committed;
    was_committed = committed;

    const double t = wisdom::ToSeconds(now - *begin);
    if (o.report_s > 0 && now >= next_report) {
      std::cout << json{{"event", "status"},
                        {"team", o.bus.team},
                        {"robot", o.bus.robot},
                        {"t_s", t},
                        {"role", tick.role},
                        {"behavior", tick.behavior},
                        {"action", action},
                        {"pose", PoseJson(tick.world_info.pose)},
                        {"has_ball", tick.world_info.has_ball},
                        {"commitment",
                         wisdom::CommitmentPhaseName(core.world().commitment().phase())}}
                       .dump()
                << std::endl;
      next_report = now + wisdom::Seconds(o.report_s);
    }
    if (game_over) {
      stop_reason = "end of the game";
      break;
    }
    if (o.run_s > 0 && t >= o.run_s) {
      stop_reason = "time";
      break;
    }
  }
  body.ClearAction();
  json roles = json::object(), behaviors = json::object();
  for (const auto& [k, v] : record.role_s) roles[k] = v;
  for (const auto& [k, v] : record.behavior_s) {
    if (!k.empty()) behaviors[k] = v;
  }
  std::cout << json{{"event", "summary"},
                    {"team", o.bus.team},
                    {"robot", o.bus.robot},
                    {"stopped", stop_reason},
                    {"game_over", game_over},
                    {"referee_commands", record.referee_commands},
                    {"teammates_heard", std::vector<int>(heard.begin(), heard.end())},
                    {"role_s", roles},
                    {"behavior_s", behaviors},
                    {"actions", record.actions},
                    {"action_starts", record.action_starts},
                    {"kicks", record.kicks},
                    {"commitments", record.commitments},
                    {"has_ball_s", record.has_ball_s},
                    {"action_failures", core.action_failures()},
                    {"world_info_refused", bus.world_info_writer().refused()},
                    {"control_ticks", ticks},
                    {"cpu_s", CpuSeconds() - cpu_at_start},
                    {"wall_s",
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_at_start)
                         .count()},
                    {"pose", PoseJson(body.pose())}}
                   .dump()
            << std::endl;
  return 0;
}

}  // namespace petrel::services
