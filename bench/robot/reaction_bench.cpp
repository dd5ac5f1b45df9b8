// robot_reaction_bench: how fast a team of robot processes reacts over DDS.
// It starts simworld (MuJoCo, the five cyan robots' devices over DDS) and five
// petrel-robot --sim processes on a DDS domain of its own on this host (shared
// memory by default, as the simulated match runs), and is itself the referee
// box. It plays cycles of
//
//     STOP -> our FREEKICK -> (the static pass's commitment) -> START -> play
//
// and measures, from its own side of DDS:
//  - stop: from writing STOP until every robot that was driving has commanded
//    zero wheel speed (its WheelVelocityCommand, as its motor board gets it);
//  - handshake: from the taker's REQUEST until both the taker and the
//    receiver are committed (their COMMITTED messages), split into the
//    protocol's own waiting window (the taker collects ACCEPTs for
//    static_pass_request_wait of sim time from the REQUEST's stamp, mapped to
//    real time through the world's clock) and the rest, from the window's end
//    to the last COMMITTED (the taker's next tick, CONFIRM, the receiver
//    waking and deciding, both COMMITTED). The REQUEST -> first ACCEPT round
//    trip runs inside the window and is reported on its own (accept).
// Prints one JSON line with --json (docs/measurements-robot.md).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "bench_common.h"
#include "petrel/comms/participant.h"
#include "petrel/comms/sim_messages.h"
#include "petrel/services/log.h"
#include "petrel/testing/subprocess.h"
#include "petrel/wisdom/commitment.h"

namespace petrel {
namespace {

using bench::Bin;
using bench::Clock;
using bench::Ms;
using bench::Percentile;
using nlohmann::json;
using std::chrono::milliseconds;

// What arrived, when (steady clock of this process), from the DDS threads.
class Observations {
 public:
  struct Wheels {
    Clock::time_point at;
    bool moving;
  };
  struct Message {
    Clock::time_point at;
    wisdom::CommitmentMessage message;
  };
  void OnWheels(int robot, const wisdom::WheelVelocityCommand& c) {
    bool moving = false;
    for (double w : c.wheel_rad_s) moving |= std::abs(w) > 1e-9;
    std::lock_guard<std::mutex> lock(mutex_);
    wheels_[robot].push_back({Clock::now(), moving});
  }
  void OnCommitment(const wisdom::CommitmentMessage& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_.push_back({Clock::now(), m});
  }
  void OnSimClock(const comms::SimClockTick& t) {
    std::lock_guard<std::mutex> lock(mutex_);
    sim_.emplace_back(Clock::now(), t.sim_time);
    if (sim_.size() > 200000) sim_.erase(sim_.begin(), sim_.begin() + 100000);
  }

  // STOP written at @p t0: the time until every robot driving at t0 commanded
  // zero, or nullopt if none was driving or one did not stop within 1 s.
  std::optional<double> StopLatencyMs(Clock::time_point t0, std::vector<double>* per_robot) {
    std::lock_guard<std::mutex> lock(mutex_);
    double worst = -1.0;
    for (const auto& [robot, list] : wheels_) {
      const Wheels* before = nullptr;
      const Wheels* zero = nullptr;
      for (const Wheels& w : list) {
        if (w.at <= t0) before = &w;
        if (w.at > t0 && !w.moving) {
          zero = &w;
          break;
        }
      }
      if (before == nullptr || !before->moving) continue;  // standing: nothing to stop
      if (zero == nullptr || zero->at - t0 > std::chrono::seconds(1)) return std::nullopt;
      const double ms = Ms(zero->at - t0);
      per_robot->push_back(ms);
      worst = std::max(worst, ms);
    }
    if (worst < 0.0) return std::nullopt;
    return worst;
  }

  // The first static-pass attempt requested after @p since that both sides
  // committed to: (REQUEST, the first ACCEPT, both COMMITTED, the REQUEST's
  // sim stamp).
  struct Handshake {
    Clock::time_point request;
    std::optional<Clock::time_point> first_accept;
    Clock::time_point committed;
    wisdom::Time request_sim{0};
  };
  std::optional<Handshake> FindHandshake(Clock::time_point since) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Message& r : messages_) {
      if (r.at < since || r.message.kind != wisdom::CommitmentKind::kRequest ||
          r.message.behavior != wisdom::RelationalBehavior::kStaticPass) {
        continue;
      }
      std::map<int, Clock::time_point> committed;
      std::optional<Clock::time_point> first_accept;
      for (const Message& c : messages_) {
        if (!first_accept && c.at >= r.at && c.message.kind == wisdom::CommitmentKind::kAccept &&
            c.message.requester == r.message.sender && c.message.attempt == r.message.attempt) {
          first_accept = c.at;
        }
        if (c.at < r.at || c.message.kind != wisdom::CommitmentKind::kCommitted ||
            c.message.requester != r.message.sender || c.message.attempt != r.message.attempt) {
          continue;
        }
        committed.emplace(c.message.sender, c.at);
      }
      if (committed.size() >= 2) {
        Clock::time_point last = r.at;
        for (const auto& [sender, at] : committed) last = std::max(last, at);
        return Handshake{r.at, first_accept, last, r.message.stamp};
      }
    }
    return std::nullopt;
  }

  // The real time at which the world's clock read @p sim (interpolated).
  std::optional<Clock::time_point> RealTimeOf(wisdom::Time sim) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 1; i < sim_.size(); ++i) {
      if (sim_[i].second < sim) continue;
      const auto& [r0, s0] = sim_[i - 1];
      const auto& [r1, s1] = sim_[i];
      if (s1 == s0) return r1;
      const double f =
          static_cast<double>((sim - s0).count()) / static_cast<double>((s1 - s0).count());
      return r0 + std::chrono::duration_cast<Clock::duration>((r1 - r0) * f);
    }
    return std::nullopt;
  }
  double RealTimeFactor() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (sim_.size() < 2) return 0.0;
    return wisdom::ToSeconds(sim_.back().second - sim_.front().second) /
           std::chrono::duration<double>(sim_.back().first - sim_.front().first).count();
  }

 private:
  std::mutex mutex_;
  std::map<int, std::vector<Wheels>> wheels_;
  std::vector<Message> messages_;
  std::vector<std::pair<Clock::time_point, wisdom::Time>> sim_;
};

struct BenchOptions {
  int cycles = 20;
  int domain = 150;
  std::string bin;                ///< where simworld and petrel-robot are
  std::string transport = "shm";  ///< "shm" or "loopback" (UDP 127.0.0.1 + shared memory)
  double sensor_hz = 50.0;        ///< the world's odometry and clock rate
  bool json = false;
  bool samples = false;  ///< add every cycle's figures to the line
};

int Run(const BenchOptions& o) {
  const int robots = 5;
  const int cycles = o.cycles;
  const int domain = o.domain;
  const std::string& bin = o.bin;
  std::vector<std::unique_ptr<testing::Subprocess>> children;
  children.push_back(std::make_unique<testing::Subprocess>(std::vector<std::string>{
      Bin(bin, "simworld"), "--robots", std::to_string(robots), "--camera", "synthetic", "--rtf",
      "1", "--domain", std::to_string(domain), "--transport", o.transport, "--sensor-hz",
      std::to_string(o.sensor_hz)}));
  testing::Subprocess poses(
      {Bin(bin, "simworld"), "--robots", std::to_string(robots), "--print-start-poses"});
  for (int i = 0; i < robots; ++i) {
    const std::optional<std::string> line = poses.ReadLine(milliseconds(30000));
    if (!line) throw std::runtime_error("simworld --print-start-poses printed no pose");
    const json p = json::parse(*line);
    const json& pose = p.at("pose");
    children.push_back(std::make_unique<testing::Subprocess>(std::vector<std::string>{
        Bin(bin, "petrel-robot"), "--sim", "--domain", std::to_string(domain), "--transport",
        o.transport, "--team", p.at("team"), "--robot", std::to_string(p.at("robot").get<int>()),
        "--start-pose",
        std::to_string(pose[0].get<double>()) + "," + std::to_string(pose[1].get<double>()) + "," +
            std::to_string(pose[2].get<double>()),
        "--team-size", std::to_string(robots), "--goalkeeper", "0", "--report", "0"}));
  }

  comms::ParticipantConfig pc;
  pc.domain_id = domain;
  pc.team = "refbox";
  pc.transport =
      o.transport == "shm" ? comms::Transport::kSharedMemory : comms::Transport::kLoopback;
  pc.name = "robot_reaction_bench";
  auto participant = comms::Participant::Create(pc);
  auto referee = participant->CreateWriter<wisdom::RefereeCommand>();
  Observations seen;
  auto commitments = participant->CreateReader<wisdom::CommitmentMessage>({"cyan", -1});
  commitments->SetListener([&](const wisdom::CommitmentMessage& m) { seen.OnCommitment(m); });
  auto clock = participant->CreateReader<comms::SimClockTick>();
  clock->SetListener([&](const comms::SimClockTick& t) { seen.OnSimClock(t); });
  std::vector<std::unique_ptr<comms::Reader<wisdom::WheelVelocityCommand>>> wheels;
  for (int r = 0; r < robots; ++r) {
    wheels.push_back(participant->CreateReader<wisdom::WheelVelocityCommand>({"cyan", r}));
    wheels.back()->SetListener(
        [&seen, r](const wisdom::WheelVelocityCommand& c) { seen.OnWheels(r, c); });
  }
  // Every robot listens to the referee and commands its wheels.
  if (!referee->WaitForReaders(robots, milliseconds(60000))) {
    throw std::runtime_error("the robots did not join the referee topic within 60 s");
  }
  for (auto& w : wheels) {
    if (!w->WaitForWriters(1, milliseconds(60000))) {
      throw std::runtime_error("a robot's wheel commands did not show up within 60 s");
    }
  }
  std::uint64_t sequence = 0;
  auto send = [&](wisdom::RefereeCommandKind kind, const std::string& team = "") {
    wisdom::RefereeCommand c;
    c.command = kind;
    c.target_team = team;
    c.sequence = ++sequence;
    c.stamp = wisdom::SteadyClock::Instance().Now();
    const Clock::time_point t0 = Clock::now();
    referee->Write(c);
    return t0;
  };
  auto pause = [](double s) {
    std::this_thread::sleep_for(std::chrono::duration<double>(s));  // the game's own pace
  };
  const double window_s = wisdom::ToSeconds(wisdom::CommitmentTimers{}.static_pass_request_wait);

  std::vector<double> stop_ms, stop_robot_ms, handshake_ms, handshake_total_ms, waiting_ms,
      accept_ms;
  int handshake_failed = 0, stop_unmeasured = 0;
  send(wisdom::RefereeCommandKind::kFirstHalf);
  pause(0.5);
  services::Progress progress("cycles", static_cast<std::uint64_t>(cycles));
  for (int cycle = 0; cycle <= cycles; ++cycle) {
    const Clock::time_point stop_at = send(wisdom::RefereeCommandKind::kStop);
    pause(1.0);
    if (cycle > 0) {  // the first STOP finds the robots standing
      if (const auto ms = seen.StopLatencyMs(stop_at, &stop_robot_ms)) {
        stop_ms.push_back(*ms);
      } else {
        ++stop_unmeasured;
      }
    }
    if (cycle == cycles) break;
    const Clock::time_point foul_at = send(wisdom::RefereeCommandKind::kFreeKick, "cyan");
    std::optional<Observations::Handshake> h;
    for (int i = 0; i < 80 && !h; ++i) {
      pause(0.1);
      h = seen.FindHandshake(foul_at);
    }
    const std::optional<Clock::time_point> window_start =
        h ? seen.RealTimeOf(h->request_sim) : std::nullopt;
    const std::optional<Clock::time_point> window_end =
        h ? seen.RealTimeOf(h->request_sim + wisdom::Seconds(window_s)) : std::nullopt;
    if (h && window_start && window_end) {
      // The taker's window opens when its clock reads the REQUEST's stamp and
      // closes window_s of sim time later; what follows is the rest.
      handshake_total_ms.push_back(Ms(h->committed - *window_start));
      waiting_ms.push_back(Ms(*window_end - *window_start));
      handshake_ms.push_back(Ms(h->committed - *window_end));
      if (h->first_accept) accept_ms.push_back(Ms(*h->first_accept - h->request));
    } else {
      ++handshake_failed;
    }
    send(wisdom::RefereeCommandKind::kStart);
    pause(3.0);  // play: the robots drive about
    progress.Update(static_cast<std::uint64_t>(cycle + 1),
                    std::to_string(handshake_failed) + " handshakes failed");
  }
  send(wisdom::RefereeCommandKind::kEndGame);
  const double rtf = seen.RealTimeFactor();
  for (auto& c : children) c->Terminate();

  json out{
      {"robots", robots},
      {"cycles", cycles},
      {"transport", o.transport},
      {"sensor_hz", o.sensor_hz},
      {"stop_p50_ms", Percentile(stop_ms, 0.5)},
      {"stop_p99_ms", Percentile(stop_ms, 0.99)},
      {"stop_max_ms", stop_ms.empty() ? 0.0 : *std::max_element(stop_ms.begin(), stop_ms.end())},
      {"stop_samples", stop_ms.size()},
      {"stop_unmeasured", stop_unmeasured},
      {"stop_robot_p50_ms", Percentile(stop_robot_ms, 0.5)},
      {"stop_robot_samples", stop_robot_ms.size()},
      {"handshake_p50_ms", Percentile(handshake_ms, 0.5)},
      {"handshake_p99_ms", Percentile(handshake_ms, 0.99)},
      {"handshake_total_p50_ms", Percentile(handshake_total_ms, 0.5)},
      {"handshake_waiting_p50_ms", Percentile(waiting_ms, 0.5)},
      {"handshake_accept_p50_ms", Percentile(accept_ms, 0.5)},
      {"handshake_accept_p99_ms", Percentile(accept_ms, 0.99)},
      {"handshake_window_s", window_s},
      {"handshake_samples", handshake_ms.size()},
      {"handshake_failed", handshake_failed},
      {"real_time_factor", rtf}};
  if (o.samples) {
    out["stop_ms"] = stop_ms;
    out["stop_robot_ms"] = stop_robot_ms;
    out["handshake_ms"] = handshake_ms;
  }
  if (o.json) {
    std::cout << out.dump() << std::endl;
  } else {
    std::cout << out.dump(2) << std::endl;
  }
  return stop_ms.empty() || handshake_ms.empty() ? 1 : 0;
}

}  // namespace
}  // namespace petrel

int main(int argc, char** argv) {
  petrel::services::InitLogging("robot_reaction_bench");
  CLI::App app{
      "robot_reaction_bench: referee STOP to zero wheel speed, and the static pass's "
      "handshake, for five petrel-robot --sim processes over DDS (docs/measurements-robot.md)"};
  petrel::services::AddLogOptions(&app);
  petrel::BenchOptions o;
  app.add_option("--cycles", o.cycles, "STOP / FREEKICK / START cycles")
      ->check(CLI::Range(1, 10000));
  app.add_option("--domain", o.domain, "DDS domain of its own")->check(CLI::Range(0, 232));
  app.add_option("--bin", o.bin, "where simworld and petrel-robot are (default: the build's bin)");
  app.add_option("--transport", o.transport,
                 "shm (shared memory, default) or loopback (UDP on 127.0.0.1 + shared memory)")
      ->check(CLI::IsMember({"shm", "loopback"}));
  app.add_option("--sensor-hz", o.sensor_hz, "the world's odometry and clock rate (default 50)")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_flag("--json", o.json, "one JSON line");
  app.add_flag("--samples", o.samples, "add every cycle's figures (stop_ms, stop_robot_ms, ...)");
  CLI11_PARSE(app, argc, argv);
  try {
    return petrel::Run(o);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
