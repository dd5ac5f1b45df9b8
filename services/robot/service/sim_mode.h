#pragma once
// petrel-robot --sim: a whole robot in the simulated world. Its body is atlas
// on the simulated devices that simworld serves over DDS; its decisions are
// the team's nets; its team talks over the team bus. Time is the simulator's
// clock, so a match runs the same at any real-time factor.

#include <optional>
#include <string>

#include "petrel/services/bus_options.h"
#include "petrel/services/shutdown_signal.h"
#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/pass_choice.h"

namespace petrel::services {

struct SimModeOptions {
  BusOptions bus;
  /// The robot's start posture, in its team's field frame (own goal at -x):
  /// where it goes for a kick-off, and where it stands when it starts unless
  /// placed_at says otherwise.
  wisdom::Pose2D start;
  /// Where the operator placed the robot, if not at its start posture
  /// (self-localization starts there).
  std::optional<wisdom::Pose2D> placed_at;
  int goalkeeper = 0;         ///< the team's keeper (runs keeper.yaml); -1 for none
  int team_size = 5;          ///< robots in the team, keeper included
  double control_hz = 50;     ///< control ticks per sim second
  double world_info_hz = 20;  ///< WorldInfo at least this often (and on change)
  double run_s = 0;           ///< stop after this many sim seconds (0: at the end of the game)
  double report_s = 1.0;      ///< a status line every this many sim seconds (0: none)
  std::string nets;           ///< the folder with robot.yaml and keeper.yaml
  double discovery_s = 30;    ///< wait this long (real time) for the world's endpoints
  /// The team wants long passes (WeWantLongPass, thesis 3.3): a supporter
  /// free of the attacker asks for one.
  bool long_passes = false;
  /// How an Attacker chooses its dynamic pass (wisdom/pass_choice.h).
  wisdom::PassChoicePolicy pass_choice = wisdom::PassChoicePolicy::kModel;
  /// The GSPN's pass-choice table (read under kModel); empty: none, the
  /// short pass.
  std::string pass_table;
  /// Receivers of our static pass (WorldModelConfig::static_pass_receivers).
  int static_pass_receivers = 1;
};

/// Runs the robot until the game ends (END_GAME / GAMEOVER), @p run_s sim
/// seconds pass, the world's clock stops for 5 s or @p shutdown. Prints JSON
/// lines: status reports and a summary. Returns the process exit code.
/// @throws on bad configuration (nets that do not load, DDS errors).
int RunSimMode(const SimModeOptions& options, ShutdownSignal* shutdown);

}  // namespace petrel::services
