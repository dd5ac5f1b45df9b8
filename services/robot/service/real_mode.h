#pragma once
// petrel-robot --config FILE.yaml: a real robot. Its body is atlas on the
// serial motor and kicker boards (the gyro on the motor board) and a camera
// through OpenCV (a V4L2 device, or a video file for tests) with atlas's
// vision; its decisions are the team's nets; its team talks over the team bus
// (a Discovery Server on Wi-Fi). Time is the machine's steady clock.

#include "petrel/services/shutdown_signal.h"
#include "robot_file.h"

namespace petrel::services {

struct RealModeOptions {
  RobotFile file;
  std::string default_nets;  ///< where robot.yaml and keeper.yaml are when the file names none
  std::string default_pass_table;  ///< the pass-choice table when the file names none
  double run_s = 0;                ///< stop after this many seconds (0: at the end of the game)
};

/// Runs the robot until the game ends, run_s passes or @p shutdown. Prints
/// JSON lines: status reports and a summary. Returns the process exit code.
/// @throws std::runtime_error naming a device that cannot be opened,
/// cortex::LoadError for nets that do not load, comms::CommsError for the bus.
int RunRealMode(const RealModeOptions& options, ShutdownSignal* shutdown);

}  // namespace petrel::services
