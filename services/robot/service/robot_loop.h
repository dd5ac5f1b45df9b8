#pragma once
// The process loop of petrel-robot, for both of its modes: it ticks the Robot
// at the control rate of the robot's clock, and at once when a referee command
// or a commitment message arrives (woken by the bus), prints a status line now
// and then and a summary at the end, as JSON lines.

#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "petrel/comms/team_bus.h"
#include "petrel/comms/wakeup.h"
#include "petrel/robot/robot.h"
#include "petrel/services/shutdown_signal.h"

namespace petrel::services {

/// Where the loop's time comes from.
class LoopTime {
 public:
  virtual ~LoopTime() = default;
  /// The robot's clock now (after applying whatever moved it).
  virtual wisdom::Time Now() = 0;
  /// When (real time) to wake up at the latest to tick at @p next, robot time.
  virtual std::chrono::steady_clock::time_point WakeBy(wisdom::Time next) = 0;
  /// Why time stopped, or empty while it runs (a simulated world that went away).
  virtual std::string Stopped() = 0;
  /// The loop is done with @p now: it ticked if a tick was due (@p ticks so
  /// far). A simulated world steps on when every robot is done (lockstep).
  virtual void Done(wisdom::Time /*now*/, std::uint64_t /*ticks*/) {}
};

/// The machine's steady clock (a real robot).
class SteadyLoopTime final : public LoopTime {
 public:
  wisdom::Time Now() override { return wisdom::SteadyClock::Instance().Now(); }
  std::chrono::steady_clock::time_point WakeBy(wisdom::Time next) override;
  std::string Stopped() override { return {}; }
};

struct LoopOptions {
  std::string mode;        ///< "real" or "sim", for the summary
  double control_hz = 50;  ///< periodic ticks per second of the robot's clock
  double report_s = 1.0;   ///< a status line every so many seconds (0: none)
  double run_s = 0;        ///< stop after this long (0: at the end of the game)
  /// Called after every tick (e.g. to report device errors). Nullable.
  std::function<void()> after_tick;
};

/// Runs @p robot until the game ends (END_GAME / GAMEOVER), run_s passes, time
/// stops or @p shutdown. @p wakeup must be the one @p bus rings. Prints status
/// lines and a summary to @p out. Returns the process exit code (0).
int RunRobotLoop(robot::Robot& robot, comms::TeamBus& bus, comms::Wakeup& wakeup, LoopTime& time,
                 const LoopOptions& options, ShutdownSignal* shutdown, std::ostream& out);

}  // namespace petrel::services
