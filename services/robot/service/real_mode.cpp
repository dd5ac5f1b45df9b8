#include "real_mode.h"

#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "pass_choice_file.h"
#include "petrel/atlas/camera_model.h"
#include "petrel/atlas/serial_boards.h"
#include "petrel/atlas/video_capture_camera.h"
#include "petrel/atlas/vision.h"
#include "petrel/atlas/vision_detection_source.h"
#include "petrel/comms/team_bus.h"
#include "petrel/comms/wakeup.h"
#include "petrel/robot/robot.h"
#include "petrel/services/log.h"
#include "robot_loop.h"

namespace petrel::services {

int RunRealMode(const RealModeOptions& o, ShutdownSignal* shutdown) {
  const RobotFile& f = o.file;
  const std::string who = f.team + "/" + std::to_string(f.robot);
  InitLogging("petrel-robot " + who);
  const wisdom::Clock& clock = wisdom::SteadyClock::Instance();

  // The devices first: a robot that cannot reach its boards says so before
  // it joins the team.
  atlas::SerialMotorBoard motor(f.motor_board.port, f.motor_board.baud, clock);
  atlas::SerialKickerBoard kicker(f.kicker_board.port, f.kicker_board.baud);
  atlas::VideoCaptureOptions video;
  video.width = f.camera.width;
  video.height = f.camera.height;
  video.loop = f.camera.loop;
  video.file_fps = f.camera.fps;
  atlas::VideoCaptureCamera camera(f.camera.source, clock, video);
  atlas::Vision vision(std::make_shared<atlas::PanoramicCameraModel>(f.camera.model));
  atlas::VisionDetectionSource detections(camera, vision);

  comms::ParticipantConfig bus_config = ToParticipantConfig(f.bus, "petrel-robot/" + who);
  bus_config.team_size = f.team_size;
  comms::TeamBus bus(bus_config);
  comms::Wakeup wakeup;
  bus.SetWakeup(&wakeup);

  robot::RobotSetup setup;
  setup.world.team = f.team;
  setup.world.robot = f.robot;
  setup.world.team_size = f.team_size;
  setup.world.goalkeeper = f.goalkeeper;
  setup.world.start_positions[f.robot] = f.start_pose;
  const std::string nets = f.nets.empty() ? o.default_nets : f.nets;
  setup.manifest = nets + (f.robot == f.goalkeeper ? "/keeper.yaml" : "/robot.yaml");
  setup.world_info_period = wisdom::Seconds(1.0 / f.world_info_hz);
  setup.world.pass_choice = f.pass_choice;
  setup.world.static_pass_receivers = f.static_pass_receivers;
  if (f.pass_choice == wisdom::PassChoicePolicy::kModel) {
    setup.world.pass_choice_table =
        ReadPassChoiceTable(f.pass_table.empty() ? o.default_pass_table : f.pass_table);
  }
  atlas::RobotDevices d;
  d.motors = &motor;
  d.encoders = &motor;
  d.gyro = &motor;
  d.battery = &motor;
  d.kicker = &kicker;
  d.ball_handler = &kicker;
  d.camera = &detections;
  robot::Robot robot(setup, d, &bus, &clock);

  std::cout << nlohmann::json{{"event", "ready"},
                              {"mode", "real"},
                              {"team", f.team},
                              {"robot", f.robot},
                              {"config", f.path},
                              {"nets", setup.manifest},
                              {"motor_board", f.motor_board.port},
                              {"kicker_board", f.kicker_board.port},
                              {"camera", f.camera.source}}
                   .dump()
            << std::endl;
  // Each device error is said once, in the log; past a hundred they are counted.
  int reported = 0, unreported = 0;
  auto report = [&](const char* board, std::vector<std::string> errors) {
    for (const std::string& e : errors) {
      if (reported < 100) {
        spdlog::error("{}: {}", board, e);
        ++reported;
      } else {
        ++unreported;
      }
    }
  };
  SteadyLoopTime time;
  LoopOptions loop;
  loop.mode = "real";
  loop.control_hz = f.control_hz;
  loop.report_s = f.report_s;
  loop.run_s = o.run_s;
  loop.after_tick = [&] {
    report("motor board", motor.TakeErrors());
    report("kicker board", kicker.TakeErrors());
  };
  const int rc = RunRobotLoop(robot, bus, wakeup, time, loop, shutdown, std::cout);
  bus.SetWakeup(nullptr);
  if (unreported > 0) {
    spdlog::error("{} more device errors", unreported);
  }
  return rc;
}

}  // namespace petrel::services
