// record_bench: does petrel-record keep every sample? Ten robots (two teams of
// five, each its own participant) publish WorldInfo at 30 Hz and commitment
// messages, a referee participant its commands, for --duration seconds, while
// a petrel-record process records the domain. Then the file is read and every
// published sample (team, robot, sequence) looked up: missing, duplicated;
// the recorder's CPU (from /proc) and the file's bytes per minute.
// One JSON line (docs/recording.md); exits 1 when a sample is missing.
#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "petrel/comms/participant.h"
#include "petrel/comms/recording.h"
#include "petrel/mcap/reader.h"
#include "petrel/services/log.h"
#include "petrel/testing/subprocess.h"

namespace petrel {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct Options {
  double duration_s = 600.0;
  int robots_per_team = 5;
  double world_info_hz = 30.0;
  double commitment_hz = 2.0;  // per robot
  double referee_hz = 0.5;
  int domain = 152;
  std::string transport = "shm";
  std::string out;
  std::string bin;
};

comms::Transport ParseTransport(const std::string& name) {
  if (name == "shm") return comms::Transport::kSharedMemory;
  if (name == "udp-loopback") return comms::Transport::kUdpLoopback;
  if (name == "loopback") return comms::Transport::kLoopback;
  throw std::invalid_argument("--transport: '" + name +
                              "' (expected shm, udp-loopback or loopback)");
}

// CPU seconds (user + system) process @p pid has used, from /proc.
double CpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream fields(text.substr(close + 2));
  std::string f;
  double utime = 0;
  double stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::stod(f);
    if (i == 15) stime = std::stod(f);
  }
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// Publishes at @p hz until @p stop, calling @p write(n) with n = 1, 2, ...;
// returns how many were written. Ticks on an absolute schedule.
template <typename Write>
std::uint64_t Run(double hz, const std::atomic<bool>& stop, Write write) {
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / hz));
  auto next = Clock::now();
  std::uint64_t n = 0;
  while (!stop) {
    write(++n);
    next += period;
    std::this_thread::sleep_until(next);
  }
  return n;
}

using Key = std::tuple<std::string, std::string, int, std::uint64_t>;  // topic, team, robot, seq

int Main(const Options& o) {
  const std::string out =
      o.out.empty() ? "/tmp/record_bench_" + std::to_string(getpid()) + ".mcap" : o.out;
  const std::string record_bin =
      o.bin.empty() ? testing::BinPath("petrel-record") : o.bin + "/petrel-record";
  testing::Subprocess recorder({record_bin, "--domain", std::to_string(o.domain), "--transport",
                                o.transport, "--out", out, "--progress", "60"});
  if (!recorder.WaitForLine("\"event\":\"ready\"", std::chrono::seconds(30))) {
    throw std::runtime_error("petrel-record did not start");
  }

  struct Robot {
    std::unique_ptr<comms::Participant> participant;
    std::unique_ptr<comms::Writer<wisdom::WorldInfo>> info;
    std::unique_ptr<comms::Writer<wisdom::CommitmentMessage>> commitment;
    std::string team;
    int number = 0;
  };
  std::vector<Robot> robots;
  for (const char* team : {"cyan", "magenta"}) {
    for (int k = 0; k < o.robots_per_team; ++k) {
      comms::ParticipantConfig c;
      c.domain_id = o.domain;
      c.team = team;
      c.robot = k;
      c.transport = ParseTransport(o.transport);
      Robot r;
      r.participant = comms::Participant::Create(c);
      r.info = r.participant->CreateWriter<wisdom::WorldInfo>();
      r.commitment = r.participant->CreateWriter<wisdom::CommitmentMessage>();
      r.team = team;
      r.number = k;
      robots.push_back(std::move(r));
    }
  }
  comms::ParticipantConfig rc;
  rc.domain_id = o.domain;
  rc.team = "referee";
  rc.transport = ParseTransport(o.transport);
  auto referee_participant = comms::Participant::Create(rc);
  auto referee = referee_participant->CreateWriter<wisdom::RefereeCommand>();

  // Every writer recorded before the first sample: 2 per robot and the referee.
  const int writers = 2 * static_cast<int>(robots.size()) + 1;
  for (int i = 0; i < 300; ++i) {
    bool all = referee->matched_readers() > 0;
    for (const Robot& r : robots)
      all = all && r.info->matched_readers() > 0 && r.commitment->matched_readers() > 0;
    if (all) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::atomic<bool> stop{false};
  std::vector<std::thread> threads;
  std::vector<std::uint64_t> info_sent(robots.size()), commitment_sent(robots.size());
  std::uint64_t referee_sent = 0;
  const double cpu_before = CpuSeconds(recorder.pid());
  const auto start = Clock::now();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    threads.emplace_back([&, i] {
      Robot& r = robots[i];
      info_sent[i] = Run(o.world_info_hz, stop, [&](std::uint64_t n) {
        wisdom::WorldInfo w;
        w.team = r.team;
        w.robot = r.number;
        w.sequence = n;
        w.stamp = wisdom::Time(static_cast<std::int64_t>(n));
        w.pose = {0.1 * static_cast<double>(n % 100), 0.5, 0.0};
        w.role = "RoleAttacker";
        w.behavior = "BehaviorBaseAttack";
        r.info->Write(w);
      });
    });
    threads.emplace_back([&, i] {
      Robot& r = robots[i];
      commitment_sent[i] = Run(o.commitment_hz, stop, [&](std::uint64_t n) {
        wisdom::CommitmentMessage m;
        m.team = r.team;
        m.sender = r.number;
        m.addressee = (r.number + 1) % o.robots_per_team;
        m.sequence = n;
        m.kind = wisdom::CommitmentKind::kRequest;
        r.commitment->Write(m);
      });
    });
  }
  threads.emplace_back([&] {
    referee_sent = Run(o.referee_hz, stop, [&](std::uint64_t n) {
      wisdom::RefereeCommand c;
      c.command =
          n % 2 == 0 ? wisdom::RefereeCommandKind::kStart : wisdom::RefereeCommandKind::kStop;
      c.sequence = n;
      referee->Write(c);
    });
  });
  std::this_thread::sleep_for(std::chrono::duration<double>(o.duration_s));
  stop = true;
  for (auto& t : threads) t.join();
  const double publish_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the last samples and repairs arrive
  const double cpu_s = CpuSeconds(recorder.pid()) - cpu_before;
  kill(recorder.pid(), SIGINT);
  if (!recorder.WaitForLine("\"event\":\"closed\"", std::chrono::seconds(60)) ||
      recorder.Wait(std::chrono::seconds(30)) != 0) {
    throw std::runtime_error("petrel-record did not close its file");
  }

  // What was published, and what the file holds.
  std::set<Key> expected;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    for (std::uint64_t n = 1; n <= info_sent[i]; ++n)
      expected.emplace("info", robots[i].team, robots[i].number, n);
    for (std::uint64_t n = 1; n <= commitment_sent[i]; ++n) {
      expected.emplace("commitment", robots[i].team, robots[i].number, n);
    }
  }
  for (std::uint64_t n = 1; n <= referee_sent; ++n) expected.emplace("referee", "", 0, n);
  const auto reader = mcap::Reader::Open(out);
  std::map<Key, int> seen;
  std::uint64_t written = 0;
  reader->ForEach([&](const mcap::Message& m) {
    ++written;
    const std::string& topic = reader->channels().at(m.channel_id).metadata.at("dds_topic");
    if (topic == "petrel/WorldInfo") {
      const auto w = comms::DecodeCdr<wisdom::WorldInfo>(m.data.data(), m.data.size());
      ++seen[{"info", w.team, w.robot, w.sequence}];
    } else if (topic == "petrel/Commitment") {
      const auto c = comms::DecodeCdr<wisdom::CommitmentMessage>(m.data.data(), m.data.size());
      ++seen[{"commitment", c.team, c.sender, c.sequence}];
    } else if (topic == "petrel/RefereeCommand") {
      const auto c = comms::DecodeCdr<wisdom::RefereeCommand>(m.data.data(), m.data.size());
      ++seen[{"referee", "", 0, c.sequence}];
    }
    return true;
  });
  std::uint64_t missing = 0;
  std::uint64_t duplicated = 0;
  for (const Key& k : expected) {
    const auto it = seen.find(k);
    if (it == seen.end()) {
      ++missing;
    } else if (it->second > 1) {
      duplicated += static_cast<std::uint64_t>(it->second - 1);
    }
  }
  const double bytes = static_cast<double>(std::filesystem::file_size(out));
  const double minutes = publish_s / 60.0;
  json result{{"duration_s", publish_s},
              {"robots", robots.size()},
              {"transport", o.transport},
              {"writers", writers},
              {"published", expected.size()},
              {"written", written},
              {"missing", missing},
              {"duplicated", duplicated},
              {"recorder_cpu_s", cpu_s},
              {"recorder_cpu_percent", 100.0 * cpu_s / publish_s},
              {"bytes", bytes},
              {"bytes_per_min", bytes / minutes},
              {"file", out}};
  std::cout << result.dump() << std::endl;
  if (o.out.empty()) std::filesystem::remove(out);
  return missing == 0 && duplicated == 0 ? 0 : 1;
}

}  // namespace
}  // namespace petrel

int main(int argc, char** argv) {
  petrel::services::InitLogging("record_bench");
  CLI::App app{
      "record_bench: does petrel-record keep every sample of ten robots? (docs/recording.md)"};
  petrel::services::AddLogOptions(&app);
  petrel::Options o;
  app.add_option("--duration", o.duration_s, "seconds of publishing")->check(CLI::PositiveNumber);
  app.add_option("--robots-per-team", o.robots_per_team, "robots of each of the two teams")
      ->check(CLI::Range(1, 16));
  app.add_option("--world-info-hz", o.world_info_hz, "WorldInfo rate per robot")
      ->check(CLI::Range(0.1, 1000.0));
  app.add_option("--domain", o.domain, "DDS domain of its own")->check(CLI::Range(0, 232));
  app.add_option("--transport", o.transport, "shm, udp-loopback or loopback");
  app.add_option("--out", o.out, "keep the recording here (default: a temporary file, removed)");
  app.add_option("--bin", o.bin, "where petrel-record is (default: this build's bin)");
  CLI11_PARSE(app, argc, argv);
  try {
    return petrel::Main(o);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
