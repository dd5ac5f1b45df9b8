// petrel-robot: one robot of a team, as one process. Both modes build the same
// robot::Robot and run the same loop (service/robot_loop.h); they differ in
// the devices and the clock:
//   --config FILE.yaml   a real robot: serial boards, a camera, the steady clock
//                        (service/real_mode.h; the file: service/robot_file.h)
//   --sim                the robot in the simulated world: simworld's device
//                        topics and its clock (service/sim_mode.h)
// Both report as JSON lines and end with the game (END_GAME / GAMEOVER).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <sstream>

#include "petrel/cortex/diagnostic.h"
#include "petrel/services/bus_options.h"
#include "petrel/services/log.h"
#include "petrel/services/shutdown_signal.h"
#include "service/real_mode.h"
#include "service/robot_file.h"
#include "service/sim_mode.h"

namespace {

petrel::wisdom::Pose2D ParsePose(const std::string& option, const std::string& text) {
  std::istringstream in(text);
  petrel::wisdom::Pose2D p;
  char c1 = 0, c2 = 0;
  if (!(in >> p.x >> c1 >> p.y >> c2 >> p.theta) || c1 != ',' || c2 != ',' ||
      !(in >> std::ws).eof()) {
    throw std::invalid_argument(option + " " + text +
                                ": expected x,y,theta (metres and radians, e.g. -3,1.5,0)");
  }
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace petrel;
  services::ShutdownSignal shutdown;
  services::InitLogging("petrel-robot");  // the modes name the robot once they know it
  CLI::App app{
      "petrel-robot: one robot of a team. --config FILE.yaml runs a real robot (serial boards, "
      "camera); --sim runs it in the simulated world (simworld)."};
  services::AddLogOptions(&app);
  std::string config;
  app.add_option("--config", config,
                 "the robot's configuration file (deploy/robots/*.yaml, docs/deploy.md): a real "
                 "robot on its serial boards and camera");
  bool sim = false;
  app.add_flag("--sim", sim, "the robot in the simulated world: simworld's devices and clock");
  double run_s = 0.0;
  app.add_option("--for", run_s,
                 "stop after this many seconds of the robot's clock (default: at the end of the "
                 "game)")
      ->check(CLI::NonNegativeNumber);
  std::string nets = PETREL_TEAM_NETS_DIR;
  app.add_option("--nets", nets, "the folder of robot.yaml and keeper.yaml (default: the team's)")
      ->check(CLI::ExistingDirectory);

  // --sim's own options (a real robot takes all of these from its file).
  services::BusOptions bus;
  services::AddBusOptions(&app, &bus);
  std::string start = "0,0,0";
  double rate_hz = 50.0;
  services::SimModeOptions sim_options;
  app.add_option("--start-pose", start,
                 "--sim: the robot's start posture (where it goes for a kick-off), x,y,theta in "
                 "the team's field frame [m, m, rad]; it stands there when it starts unless "
                 "--placed-at says otherwise");
  std::string placed_at;
  app.add_option("--placed-at", placed_at,
                 "--sim: where the robot stands when it starts, if not at its --start-pose "
                 "(x,y,theta; self-localization starts there)");
  app.add_option("--rate", rate_hz, "--sim: control ticks per second of sim time")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--world-info-hz", sim_options.world_info_hz,
                 "--sim: WorldInfo at least this often per second (and when its flags, role or "
                 "ball change)")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_option("--goalkeeper", sim_options.goalkeeper, "--sim: the team's keeper (-1: none)")
      ->check(CLI::Range(-1, 255));
  app.add_option("--team-size", sim_options.team_size, "--sim: robots in the team")
      ->check(CLI::Range(1, 16));
  app.add_flag("--long-passes", sim_options.long_passes,
               "--sim: the team wants long passes (WeWantLongPass: a free supporter asks for one)");
  std::string pass_choice = "model";
  app.add_option("--pass-choice", pass_choice,
                 "--sim: how an Attacker chooses its dynamic pass: model (the GSPN's odds, "
                 "--pass-table), short or long (always that pass)")
      ->check(CLI::IsMember({"model", "short", "long"}));
  sim_options.pass_table = PETREL_PASS_CHOICE_TABLE;
  app.add_option("--pass-table", sim_options.pass_table,
                 "--sim: the GSPN's pass-choice table (default: the repository's, written by "
                 "cortex/nets/analysis/pass_choice.py)");
  app.add_option("--static-pass-receivers", sim_options.static_pass_receivers,
                 "--sim: receivers of our static pass: 1, or 2 (a fallback receiver, three "
                 "robots)")
      ->check(CLI::Range(1, 2));
  app.add_option("--report", sim_options.report_s, "--sim: a status line every this many s")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    if (sim && !config.empty()) {
      spdlog::error(
          "--sim and --config exclude each other: a robot runs in the simulated world or on its "
          "own devices");
      return 2;
    }
    if (!sim && config.empty()) {
      spdlog::error(
          "say what to run: --config FILE.yaml for a real robot (its team, number, bus and "
          "devices; examples in deploy/robots/), or --sim for a robot in the simulated world "
          "(with simworld running). See --help.");
      return 2;
    }
    if (sim) {
      sim_options.bus = bus;
      sim_options.start = ParsePose("--start-pose", start);
      if (!placed_at.empty()) sim_options.placed_at = ParsePose("--placed-at", placed_at);
      sim_options.control_hz = rate_hz;
      sim_options.run_s = run_s;
      sim_options.nets = nets;
      sim_options.pass_choice = *wisdom::ParsePassChoicePolicy(pass_choice);
      return services::RunSimMode(sim_options, &shutdown);
    }
    services::RealModeOptions real;
    real.file = services::ReadRobotFile(config);
    real.default_nets = nets;
    real.default_pass_table = sim_options.pass_table;
    real.run_s = run_s;
    return services::RunRealMode(real, &shutdown);
  } catch (const cortex::LoadError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
