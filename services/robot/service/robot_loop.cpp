#include "robot_loop.h"

#include <sys/resource.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "petrel/services/message_json.h"
#include "petrel/wisdom/commitment.h"

namespace petrel::services {
namespace {

using nlohmann::json;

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

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

std::chrono::steady_clock::time_point SteadyLoopTime::WakeBy(wisdom::Time next) {
  const wisdom::Time now = Now();
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
             std::max(next - now, wisdom::Duration{0}));
}

int RunRobotLoop(robot::Robot& robot, comms::TeamBus& bus, comms::Wakeup& wakeup, LoopTime& time,
                 const LoopOptions& o, ShutdownSignal* shutdown, std::ostream& out) {
  const wisdom::WorldModel& world = robot.world();
  const std::string& team = world.config().team;
  const int number = world.robot();
  const wisdom::Duration period = wisdom::Seconds(1.0 / o.control_hz);
  const double cpu_at_start = CpuSeconds();
  const auto wall_at_start = std::chrono::steady_clock::now();
  std::vector<double> compute_ms;  // wall time inside Robot::Tick
  compute_ms.reserve(1 << 16);
  std::uint64_t periodic = 0, woken = 0;
  std::string stop_reason = "shutdown";
  const wisdom::Time begin = time.Now();
  wisdom::Time next_tick = begin, next_report = begin;
  while (true) {
    if (shutdown->Requested()) break;
    wisdom::Time now = time.Now();
    const std::string stopped = time.Stopped();
    if (!stopped.empty()) {
      stop_reason = stopped;
      break;
    }
    const bool urgent = bus.HasUrgent();
    const bool due = now >= next_tick;
    if (!urgent && !due) {
      time.Done(now, periodic + woken);
      // Sleep until the next tick, a referee command, a commitment message or
      // (simulated time) the world's next clock tick; look at the signals at
      // least every 100 ms.
      const auto limit = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
      wakeup.WaitUntil(std::min(time.WakeBy(next_tick), limit));
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const robot::TickReport& tick = robot.Tick(now);
    compute_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (o.after_tick) o.after_tick();
    if (due) {
      ++periodic;
      next_tick = std::max(next_tick + period, now);
    } else {
      ++woken;
    }
    time.Done(now, periodic + woken);
    const double t = wisdom::ToSeconds(now - begin);
    if (o.report_s > 0 && now >= next_report) {
      out << json{{"event", "status"},
                  {"team", team},
                  {"robot", number},
                  {"t_s", t},
                  {"role", tick.role},
                  {"behavior", tick.behavior},
                  {"action", tick.commander.substr(tick.commander.rfind(':') + 1)},
                  {"pose", PoseJson(robot.last_published().pose)},
                  {"has_ball", robot.last_published().has_ball},
                  {"wheels", robot.body().last_wheels()},
                  {"commitment", wisdom::CommitmentPhaseName(world.commitment().phase())},
                  {"pass_choice", robot.last_published().pass_outlook}}
                 .dump()
          << std::endl;
      next_report = now + wisdom::Seconds(o.report_s);
    }
    if (robot.game_over()) {
      stop_reason = "end of the game";
      break;
    }
    if (o.run_s > 0 && t >= o.run_s) {
      stop_reason = "time";
      break;
    }
  }
  robot.mutable_body()->Halt(time.Now());
  const robot::RobotRecord& r = robot.record();
  json roles = json::object(), behaviors = json::object();
  for (const auto& [k, v] : r.role_s) roles[k] = v;
  for (const auto& [k, v] : r.behavior_s) behaviors[k] = v;
  const double cpu_s = CpuSeconds() - cpu_at_start;
  const std::uint64_t ticks = periodic + woken;
  // The robot's own clock: sim seconds in sim mode. Periodic ticks per second
  // of it show whether the robot kept its control rate.
  const double clock_s = wisdom::ToSeconds(time.Now() - begin);
  out << json{{"event", "summary"},
              {"mode", o.mode},
              {"team", team},
              {"robot", number},
              {"stopped", stop_reason},
              {"game_over", robot.game_over()},
              {"referee_commands", r.referee_commands},
              {"teammates_heard",
               std::vector<int>(r.teammates_heard.begin(), r.teammates_heard.end())},
              {"role_s", roles},
              {"behavior_s", behaviors},
              {"actions", r.actions},
              {"action_starts", r.body_actions},
              {"kicks", robot.body().kicks()},
              {"commitments", r.commitments},
              {"passes_received", r.passes_received},
              {"pass_choices", r.pass_choices},
              {"has_ball_s", r.has_ball_s},
              {"action_failures", robot.action_failures()},
              {"body_failures", robot.body_failures().size()},
              {"body_failures_first",
               std::vector<std::string>(robot.body_failures().begin(),
                                        robot.body_failures().begin() +
                                            static_cast<std::ptrdiff_t>(std::min<std::size_t>(
                                                10, robot.body_failures().size())))},
              {"action_conflicts", robot.conflicts()},
              {"world_infos_sent", r.world_infos_sent},
              {"world_info_refused", bus.world_info_writer().refused()},
              {"samples_rejected", bus.rejected()},
              {"control_ticks", ticks},
              {"periodic_ticks", periodic},
              {"clock_s", clock_s},
              {"periodic_hz", clock_s > 0 ? static_cast<double>(periodic) / clock_s : 0.0},
              {"arrival_ticks", woken},
              {"cpu_s", cpu_s},
              {"cpu_ms_per_tick", ticks > 0 ? 1e3 * cpu_s / static_cast<double>(ticks) : 0.0},
              {"tick_ms_p50", Percentile(compute_ms, 0.5)},
              {"tick_ms_p99", Percentile(compute_ms, 0.99)},
              {"wall_s",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_at_start)
                   .count()},
              {"pose", PoseJson(robot.body().pose())}}
             .dump()
      << std::endl;
  return 0;
}

}  // namespace petrel::services
