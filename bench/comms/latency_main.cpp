// comms_latency: round-trip latency of WorldInfo and CommitmentMessage between
// two processes, through the team bus and through raw Fast DDS in the same run,
// over shared memory and over UDP on loopback. Raw and bus round trips
// alternate (one each, by default) so both see the same machine load. Prints a table and one JSON
// line. With --security DIR the comparison is the team bus in the clear against
// the team bus with DDS Security (DIR from deploy/security/make-pki.sh --replay;
// docs/security.md), alternating the same way.
//
//   comms_latency [--round-trips N] [--blocks B] [--security DIR]
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "latency.h"
#include "petrel/services/log.h"
#include "petrel/services/shutdown_signal.h"

extern char** environ;

namespace petrel::bench {

const char* PayloadName(Payload p) {
  return p == Payload::kWorldInfo ? "world_info" : "commitment";
}
const char* WireName(Wire w) {
  return w == Wire::kSharedMemory ? "shm" : "udp";
}

namespace {

// Benchmark domains: 40-49 (tests use 1-39, see tests/support/.../domains.h).
constexpr int kFirstDomain = 40;

struct Child {
  pid_t pid = -1;
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      int status = 0;
      waitpid(pid, &status, 0);
    }
  }
};

void SpawnEcho(const std::string& self, const char* api, Payload payload, Wire wire, int domain,
               const std::string& security, Child* child) {
  std::vector<std::string> args = {
      self,     "--echo",       api,        "--payload",           PayloadName(payload),
      "--wire", WireName(wire), "--domain", std::to_string(domain)};
  if (!security.empty()) args.insert(args.end(), {"--security", security});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (posix_spawn(&child->pid, self.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start the echo process");
  }
}

struct Stats {
  double median_us = 0, p99_us = 0, mean_us = 0;
  int lost = 0;
  std::size_t n = 0;
};

Stats Summarize(std::vector<double> v, int lost) {
  Stats s;
  s.lost = lost;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median_us = v[v.size() / 2];
  s.p99_us = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * v.size()))];
  double sum = 0;
  for (double x : v) sum += x;
  s.mean_us = sum / v.size();
  return s;
}

// "raw" and "bus" below are the baseline and the measured case: raw Fast DDS
// and the team bus, or (with @p security) the team bus in the clear and secured.
nlohmann::json Measure(const std::string& self, Payload payload, Wire wire, int domain,
                       int round_trips, int blocks, const std::string& security) {
  const bool secured = !security.empty();
  Child raw_echo, bus_echo;
  SpawnEcho(self, secured ? "bus" : "raw", payload, wire, domain, "", &raw_echo);
  SpawnEcho(self, "bus", payload, wire, domain + 1, security, &bus_echo);
  auto raw = secured ? MakeBusPinger(payload, wire, domain) : MakeRawPinger(payload, wire, domain);
  auto bus = MakeBusPinger(payload, wire, domain + 1, security);
  if (!raw->WaitMatched(std::chrono::seconds(30)) || !bus->WaitMatched(std::chrono::seconds(30))) {
    throw std::runtime_error("echo processes never matched");
  }
  const auto timeout = std::chrono::milliseconds(200);
  for (int i = 0; i < 300; ++i) {  // warm-up: caches, allocators, socket buffers
    raw->RoundTrip(timeout);
    bus->RoundTrip(timeout);
  }
  std::vector<double> raw_rtt, bus_rtt;
  int raw_lost = 0, bus_lost = 0;
  if (blocks <= 0) blocks = round_trips;
  const int per_block = std::max(1, round_trips / blocks);
  for (int b = 0; b < blocks; ++b) {
    for (int i = 0; i < per_block; ++i) {
      const double r = raw->RoundTrip(timeout);
      r < 0 ? ++raw_lost : (raw_rtt.push_back(r), 0);
    }
    for (int i = 0; i < per_block; ++i) {
      const double r = bus->RoundTrip(timeout);
      r < 0 ? ++bus_lost : (bus_rtt.push_back(r), 0);
    }
  }
  const Stats rs = Summarize(raw_rtt, raw_lost);
  const Stats bs = Summarize(bus_rtt, bus_lost);
  const double overhead = rs.median_us > 0 ? 100.0 * (bs.median_us / rs.median_us - 1.0) : 0;
  const char* base = secured ? "bus" : "raw";
  const char* measured = secured ? "secure" : "bus";
  // The case's row for people, in the log; stdout has the JSON line only.
  spdlog::info(
      "{:<11} {:<4} | {} median {:7.1f} us  p99 {:7.1f} us | {} median {:7.1f} us  p99 {:7.1f} us"
      " | {} overhead {:+5.1f} % | lost {} {} {} {}",
      PayloadName(payload), WireName(wire), base, rs.median_us, rs.p99_us, measured, bs.median_us,
      bs.p99_us, measured, overhead, base, rs.lost, measured, bs.lost);
  return {{"payload", PayloadName(payload)},
          {"wire", WireName(wire)},
          {"round_trips", rs.n},
          {base, {{"median_us", rs.median_us}, {"p99_us", rs.p99_us}, {"lost", rs.lost}}},
          {measured, {{"median_us", bs.median_us}, {"p99_us", bs.p99_us}, {"lost", bs.lost}}},
          {"median_overhead_percent", overhead}};
}

}  // namespace
}  // namespace petrel::bench

int main(int argc, char** argv) {
  using namespace petrel::bench;
  petrel::services::ShutdownSignal shutdown;
  petrel::services::InitLogging("comms_latency");
  CLI::App app{"comms_latency: round trips through the team bus and raw Fast DDS"};
  petrel::services::AddLogOptions(&app);
  int round_trips = 5000;
  int blocks = 0;  // 0: alternate raw and bus every round trip
  std::string echo, payload_name = "world_info", wire_name = "shm";
  int domain = 0;
  app.add_option("--round-trips", round_trips, "measured round trips per API and case");
  app.add_option("--blocks", blocks, "alternating raw/bus blocks (default: every round trip)");
  app.add_option("--echo", echo, "internal: run as the echo process (raw|bus)");
  app.add_option("--payload", payload_name, "internal");
  app.add_option("--wire", wire_name, "internal");
  app.add_option("--domain", domain, "internal");
  std::string security;
  app.add_option("--security", security,
                 "compare the team bus in the clear with DDS Security: a directory of "
                 "deploy/security/make-pki.sh --replay (docs/security.md)");
  CLI11_PARSE(app, argc, argv);

  if (!echo.empty()) {
    const Payload payload =
        payload_name == "world_info" ? Payload::kWorldInfo : Payload::kCommitment;
    const Wire wire = wire_name == "shm" ? Wire::kSharedMemory : Wire::kUdpLoopback;
    auto wait = [&] {
      while (!shutdown.WaitFor(std::chrono::seconds(1))) {
      }
    };
    echo == "raw" ? RunRawEcho(payload, wire, domain, wait)
                  : RunBusEcho(payload, wire, domain, security, wait);
    return 0;
  }

  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return 1;
  self[n] = '\0';
  nlohmann::json results = nlohmann::json::array();
  int next_domain = kFirstDomain;
  petrel::services::Progress progress("cases", 4, std::chrono::seconds(5),
                                      std::chrono::milliseconds(0));
  for (const Wire wire : {Wire::kSharedMemory, Wire::kUdpLoopback}) {
    for (const Payload payload : {Payload::kWorldInfo, Payload::kCommitment}) {
      results.push_back(Measure(self, payload, wire, next_domain, round_trips, blocks, security));
      next_domain += 2;
      progress.Update(results.size());
    }
  }
  std::cout << nlohmann::json{{"comms_latency", results}}.dump() << std::endl;
  return 0;
}
