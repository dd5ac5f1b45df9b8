#pragma once
// The configuration file of one real robot (petrel-robot --config FILE.yaml):
// who it is, how it reaches its team, and its devices. deploy/robots/ holds an
// example per robot of a team; docs/deploy.md explains every key.

#include <string>
#include <string_view>

#include "petrel/atlas/camera_model.h"
#include "petrel/services/bus_options.h"
#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/pass_choice.h"

namespace petrel::services {

struct SerialDeviceConfig {
  std::string port;  ///< e.g. /dev/ttyUSB0
  int baud = 115200;
};

struct CameraConfig {
  /// A V4L2 device ("/dev/video0" or its number) or a video file.
  std::string source;
  int width = 0;  ///< requested from a device (0: its default)
  int height = 0;
  bool loop = false;                   ///< a video file starts again at its end (tests)
  double fps = 0.0;                    ///< a video file's frame rate (0: the file's own)
  atlas::PanoramicCameraParams model;  ///< the optics vision inverts
};

struct RobotFile {
  std::string path;  ///< where it was read from, for messages

  std::string team;
  int robot = 0;
  int team_size = 5;
  int goalkeeper = -1;  ///< the team's keeper; -1: none
  wisdom::Pose2D start_pose;
  std::string nets;  ///< the folder with robot.yaml and keeper.yaml; empty: the team's nets
  double control_hz = 50.0;
  double world_info_hz = 20.0;  ///< WorldInfo at least this often (and on change)
  double report_s = 1.0;        ///< a status line every so many seconds (0: none)
  /// How an Attacker chooses its dynamic pass: "model" (the GSPN's table),
  /// "short" or "long" (wisdom/pass_choice.h).
  wisdom::PassChoicePolicy pass_choice = wisdom::PassChoicePolicy::kModel;
  std::string pass_table;  ///< the table; empty: the repository's
  /// Receivers of our static pass (WorldModelConfig::static_pass_receivers).
  int static_pass_receivers = 1;
  BusOptions bus;  ///< team and robot copied from above

  SerialDeviceConfig motor_board;
  SerialDeviceConfig kicker_board;
  std::string gyro = "motor_board";  ///< where the rate gyro is read: the motor board
  CameraConfig camera;
};

/// Parses the text of a robot file; relative paths (camera video files, nets)
/// are resolved against @p base_directory.
/// @throws cortex::LoadError listing every problem as `FILE:LINE: error: what
/// (expected what)`: malformed YAML, unknown keys, missing keys, bad values.
RobotFile ParseRobotFile(std::string_view text, const std::string& file,
                         const std::string& base_directory);
/// Reads and parses the file at @p path. @throws cortex::LoadError as above
/// (also when the file cannot be read).
RobotFile ReadRobotFile(const std::string& path);

}  // namespace petrel::services
