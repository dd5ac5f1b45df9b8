#include "sim_mode.h"

#include <spdlog/spdlog.h>

#include <iostream>

#include "pass_choice_file.h"
#include "petrel/atlas/dds_devices.h"
#include "petrel/comms/team_bus.h"
#include "petrel/comms/wakeup.h"
#include "petrel/robot/robot.h"
#include "petrel/services/log.h"
#include "robot_loop.h"

namespace petrel::services {
namespace {

using std::chrono::milliseconds;

// The simulator's clock: it moves with the world's SimClockTicks, which also
// wake the loop; five real seconds without one mean the world went away (a
// world in lockstep that waits for a robot repeats its last tick).
class SimLoopTime final : public LoopTime {
 public:
  explicit SimLoopTime(atlas::SimClockFollower* clock) : clock_(clock) {}
  wisdom::Time Now() override {
    clock_->Update();
    if (clock_->received() != received_) {
      received_ = clock_->received();
      last_move_ = std::chrono::steady_clock::now();
    }
    return clock_->clock().Now();
  }
  std::chrono::steady_clock::time_point WakeBy(wisdom::Time /*next*/) override {
    return std::chrono::steady_clock::now() + milliseconds(100);
  }
  std::string Stopped() override {
    return std::chrono::steady_clock::now() - last_move_ > std::chrono::seconds(5)
               ? "the world's clock stopped"
               : "";
  }
  // Once per sim time; again after 100 ms (real time) on the same one, since
  // the world may wait on it and a best-effort sample can be lost.
  void Done(wisdom::Time now, std::uint64_t ticks) override {
    const auto wall = std::chrono::steady_clock::now();
    if (now == done_at_ && wall - done_sent_ < milliseconds(100)) return;
    clock_->Done(now, ticks);
    done_at_ = now;
    done_sent_ = wall;
  }

 private:
  atlas::SimClockFollower* clock_;
  std::chrono::steady_clock::time_point last_move_ = std::chrono::steady_clock::now();
  std::uint64_t received_ = 0;
  wisdom::Time done_at_{-1};
  std::chrono::steady_clock::time_point done_sent_;
};

}  // namespace

int RunSimMode(const SimModeOptions& o, ShutdownSignal* shutdown) {
  const std::string who = o.bus.team + "/" + std::to_string(o.bus.robot);
  InitLogging("petrel-robot " + who);
  // Everything on the world's clock, the bus's injected delays (--fault) too.
  wisdom::ManualClock sim_clock;
  comms::ParticipantConfig bus_config = ToParticipantConfig(o.bus, "petrel-robot/" + who);
  bus_config.clock = &sim_clock;
  // Every process of a simulated match stamps with the world's clock, so a
  // stamp far ahead of it is wrong (docs/comms.md, "Checked samples").
  bus_config.max_stamp_lead = wisdom::Seconds(10);
  bus_config.team_size = o.team_size;
  comms::TeamBus bus(bus_config);
  atlas::DdsDevices devices(bus.participant(), atlas::DeviceAddress{});
  atlas::SimClockFollower clock(bus.participant(), &sim_clock);
  comms::Wakeup wakeup;
  bus.SetWakeup(&wakeup);
  clock.reader().SetWakeup(&wakeup);

  robot::RobotSetup setup;
  setup.world.team = o.bus.team;
  setup.world.robot = o.bus.robot;
  setup.world.team_size = o.team_size;
  setup.world.goalkeeper = o.goalkeeper;
  setup.world.start_positions[o.bus.robot] = o.start;
  setup.placed_at = o.placed_at;
  setup.world.we_want_long_pass = o.long_passes;
  setup.world.pass_choice = o.pass_choice;
  setup.world.static_pass_receivers = o.static_pass_receivers;
  if (o.pass_choice == wisdom::PassChoicePolicy::kModel && !o.pass_table.empty()) {
    setup.world.pass_choice_table = ReadPassChoiceTable(o.pass_table);
  }
  const bool keeper = o.bus.robot == o.goalkeeper;
  setup.manifest = o.nets + (keeper ? "/keeper.yaml" : "/robot.yaml");
  setup.world_info_period = wisdom::Seconds(1.0 / o.world_info_hz);
  atlas::RobotDevices d;
  d.motors = &devices.motors;
  d.kicker = &devices.kicker;
  d.ball_handler = &devices.ball_handler;
  d.encoders = &devices.odometry;
  d.gyro = &devices.odometry;
  d.battery = &devices.odometry;
  d.camera = &devices.detections;
  robot::Robot robot(setup, d, &bus, &clock.clock());

  // Discovery (real time): the world's clock and this robot's devices.
  const auto wait = milliseconds(static_cast<int>(o.discovery_s * 1000));
  if (!clock.reader().WaitForWriters(1, wait) ||
      !devices.odometry.reader().WaitForWriters(1, wait) ||
      !devices.motors.writer().WaitForReaders(1, wait)) {
    spdlog::error(
        "no simulated world serves this robot on domain {} (start simworld with this team and "
        "robot)",
        o.bus.domain);
    return 3;
  }
  // The first tick waits for the world's clock.
  if (!clock.reader().WaitForData(milliseconds(5000))) {
    spdlog::error("the world's clock does not tick");
    return 3;
  }
  SimLoopTime time(&clock);
  LoopOptions loop;
  loop.mode = "sim";
  loop.control_hz = o.control_hz;
  loop.report_s = o.report_s;
  loop.run_s = o.run_s;
  const int rc = RunRobotLoop(robot, bus, wakeup, time, loop, shutdown, std::cout);
  bus.SetWakeup(nullptr);
  clock.reader().SetWakeup(nullptr);
  return rc;
}

}  // namespace petrel::services
