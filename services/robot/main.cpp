// petrel-robot: one robot of a team, as one process.
//   --sim: the whole robot in the simulated world (sim_robot.h): atlas on the
//          devices simworld serves, the team's nets deciding, the team bus.
//   otherwise: the robot's presence on the team bus alone: it publishes its
//          WorldInfo at the control rate, keeps its teammates' latest (ignoring
//          any older than 1 s, as the thesis does) and follows the referee.
// Both report as JSON lines and end with the game (END_GAME / GAMEOVER).
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "petrel/comms/team_bus.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/message_json.h"
#include "petrel/services/shutdown_signal.h"
#include "sim_robot.h"

namespace petrel::services {
namespace {

using nlohmann::json;
using wisdom::Duration;
using wisdom::Time;

constexpr Duration kTeammateTimeout = std::chrono::seconds(1);

wisdom::Pose2D ParsePose(const std::string& text) {
  std::istringstream in(text);
  wisdom::Pose2D p;
  char c1 = 0, c2 = 0;
  if (!(in >> p.x >> c1 >> p.y >> c2 >> p.theta) || c1 != ',' || c2 != ',') {
    throw std::invalid_argument("--start-pose " + text + ": expected x,y,theta");
  }
  return p;
}

struct Teammate {
  wisdom::WorldInfo info;
  Time received{0};
};

int Run(const BusOptions& options, const wisdom::Pose2D& start, double rate_hz, double run_s,
        ShutdownSignal* shutdown) {
  const wisdom::Clock& clock = wisdom::SteadyClock::Instance();
  comms::TeamBus bus(ToParticipantConfig(
      options, "petrel-robot/" + options.team + "/" + std::to_string(options.robot)));
  std::map<int, Teammate> teammates;
  std::set<int> ever_heard;
  std::size_t foreign = 0;  // world info from another team: must never happen
  wisdom::RefereeCommand game;
  std::size_t referee_commands = 0;
  const Time begin = clock.Now();
  Time next_report = begin;
  const auto period = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::duration<double>(1.0 / rate_hz));
  std::vector<wisdom::WorldInfo> infos;
  std::vector<wisdom::RefereeCommand> commands;
  bool game_over = false;
  while (!game_over && !shutdown->WaitFor(period)) {
    const Time now = clock.Now();
    infos.clear();
    bus.TakeWorldInfo(&infos);
    for (auto& info : infos) {
      if (info.team != options.team) {
        ++foreign;
        continue;
      }
      ever_heard.insert(info.robot);
      teammates[info.robot] = {std::move(info), now};
    }
    commands.clear();
    bus.TakeRefereeCommands(&commands);
    for (const auto& c : commands) {
      game = c;
      ++referee_commands;
      if (c.command == wisdom::RefereeCommandKind::kEndGame ||
          c.command == wisdom::RefereeCommandKind::kGameOver) {
        game_over = true;
      }
    }
    wisdom::WorldInfo me;
    me.pose = start;
    me.motors_on = true;
    me.running = true;
    me.role = "RoleDefender";  // the thesis' safe start role, until the cortex decides
    bus.Publish(me);

    if (now >= next_report || game_over) {
      json fresh = json::array();
      for (const auto& [robot, t] : teammates) {
        if (now - t.received <= kTeammateTimeout) fresh.push_back(robot);
      }
      std::cout << json{{"event", "status"},
                        {"robot", options.robot},
                        {"team", options.team},
                        {"t_s", wisdom::ToSeconds(now - begin)},
                        {"teammates", fresh},
                        {"referee", wisdom::RefereeCommandName(game.command)},
                        {"referee_target",
                         game.TargetFor(options.team) == wisdom::RefereeTarget::kOurs     ? "ours"
                         : game.TargetFor(options.team) == wisdom::RefereeTarget::kTheirs ? "theirs"
                                                                                          : "both"}}
                       .dump()
                << std::endl;
      next_report = now + std::chrono::seconds(1);
    }
    if (run_s > 0 && now - begin > wisdom::Seconds(run_s)) break;
  }
  std::cout << json{{"event", "summary"},         {"robot", options.robot},
                    {"team", options.team},       {"teammates_heard", ever_heard},
                    {"foreign_samples", foreign}, {"referee_commands", referee_commands},
                    {"game_over", game_over}}
                   .dump()
            << std::endl;
  return 0;
}

}  // namespace
}  // namespace petrel::services

int main(int argc, char** argv) {
  using namespace petrel;
  services::ShutdownSignal shutdown;
  CLI::App app{"petrel-robot: one robot of a team on the bus"};
  services::BusOptions bus;
  services::AddBusOptions(&app, &bus);
  std::string start = "0,0,0";
  double rate_hz = 10.0;
  double run_s = 0.0;
  app.add_option("--start-pose", start, "x,y,theta on the field [m, m, rad]");
  app.add_option("--rate", rate_hz, "control and WorldInfo rate [Hz]")
      ->check(CLI::Range(1.0, 200.0));
  app.add_option("--for", run_s, "stop after this many seconds (default: at the end of the game)");
  bool sim = false;
  services::SimRobotOptions sim_options;
  sim_options.nets = PETREL_TEAM_NETS_DIR;
  app.add_flag("--sim", sim,
               "the whole robot in the simulated world: atlas on simworld's devices, the "
               "team's nets, sim time (--rate is the control rate, --for counts sim seconds)");
  app.add_option("--goalkeeper", sim_options.goalkeeper, "--sim: the team's keeper (-1: none)");
  app.add_option("--team-size", sim_options.team_size, "--sim: robots in the team")
      ->check(CLI::Range(1, 16));
  app.add_option("--nets", sim_options.nets, "--sim: the folder of robot.yaml and keeper.yaml")
      ->check(CLI::ExistingDirectory);
  app.add_option("--report", sim_options.report_s, "--sim: a status line every this many s");
  CLI11_PARSE(app, argc, argv);
  try {
    if (sim) {
      sim_options.bus = bus;
      sim_options.start = services::ParsePose(start);
      sim_options.control_hz = app.count("--rate") ? rate_hz : 50.0;
      sim_options.run_s = run_s;
      return services::RunSimRobot(sim_options, &shutdown);
    }
    return services::Run(bus, services::ParsePose(start), rate_hz, run_s, &shutdown);
  } catch (const std::exception& e) {
    std::cerr << "petrel-robot: error: " << e.what() << "\n";
    return 2;
  }
}
