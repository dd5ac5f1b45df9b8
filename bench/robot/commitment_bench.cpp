// commitment_bench: the commitment protocol between robot processes over real
// DDS, with packet loss below DDS.
//
// It builds a team lab (deploy/netns/team-lab.sh: one network namespace per
// robot, a hub joining them, LOSS % of every robot-to-robot UDP packet dropped
// at the receiver, discovery included), moves itself into the hub, starts
// simworld there (the robots' devices; the hub's traffic is not dropped) and
// one petrel-robot --sim per robot namespace, and is the referee box. Each
// attempt of the static pass (2.5.1, 3.4.1) is
//
//     STOP -> our FREEKICK -> the taker's REQUEST ... both committed or not
//          -> (established: half a second in the relational behaviours) -> STOP
//
// and the world needs no scripting between attempts: the ball lies where the
// taker and the receiver see it (simworld --ball), the game never starts, so
// nobody kicks and every attempt begins from the same set piece.
//
// From the hub it sees every robot's commitment messages and WorldInfo (its
// behaviour, published at once when it changes) and reports:
//  - established: both the taker (BehaviorFoulTaker) and a receiver
//    (BehaviorFoulReceiver) were in their relational behaviours at once within
//    kAttemptWindow of the FREEKICK; establish_p50_s / _p99_s from FREEKICK to
//    that moment (the taker's 3 s collection window included);
//  - failed: why not, from the messages of the attempt (no_request,
//    no_accept, no_confirm, no_committed, not_relational);
//  - one_sided_max_s: the longest time exactly one robot was in a relational
//    behaviour (committed, its partner not), over the whole run, teardowns at
//    STOP included; one_sided_bound_s is the protocol's bound for it
//    (committed_wait + the 1 s teammate timeout + 0.1 s).
//
// Needs root for the namespaces (CAP_NET_ADMIN, and CAP_SYS_ADMIN to enter
// them; without root it exits 77, "skipped"); --no-netns runs on this host's
// shared memory without loss instead.
// docs/measurements-robot.md has the figures and the commands.
#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "bench_common.h"
#include "petrel/comms/participant.h"
#include "petrel/wisdom/commitment.h"

namespace petrel {
namespace {

using bench::Bin;
using bench::Clock;
using bench::Percentile;
using nlohmann::json;
using std::chrono::milliseconds;

constexpr std::chrono::seconds kAttemptWindow{8};
const char* const kTaker = "BehaviorFoulTaker";
const char* const kReceiver = "BehaviorFoulReceiver";

struct BenchOptions {
  std::string kind = "static";
  int robots = 2;
  int attempts = 20;
  int loss = 0;  ///< percent, 0..100
  int domain = 155;
  bool netns = true;
  std::string bin;
  bool json = false;
  bool verbose = false;  ///< every behaviour change and message on stderr
};

// What arrived and when, from the DDS threads.
class Observations {
 public:
  explicit Observations(bool verbose) : verbose_(verbose) {}
  void OnWorldInfo(const wisdom::WorldInfo& w) {
    std::lock_guard<std::mutex> lock(mutex_);
    const Clock::time_point now = Clock::now();
    if (verbose_ && behavior_[w.robot] != w.behavior) {
      std::cerr << "robot " << w.robot << ": " << w.role << " / " << w.behavior << "\n";
    }
    const bool relational = w.behavior == kTaker || w.behavior == kReceiver;
    behavior_[w.robot] = w.behavior;
    relational_[w.robot] = relational;
    int in = 0;
    bool taker = false, receiver = false;
    for (const auto& [robot, r] : relational_) {
      in += r ? 1 : 0;
      taker |= behavior_[robot] == kTaker;
      receiver |= behavior_[robot] == kReceiver;
    }
    if (in == 1 && !one_sided_since_) one_sided_since_ = now;
    if (in != 1 && one_sided_since_) {
      one_sided_max_s_ = std::max(one_sided_max_s_, bench::Seconds(now - *one_sided_since_));
      one_sided_since_.reset();
    }
    if (taker && receiver && !both_since_) both_since_ = now;
    if (!(taker && receiver)) both_since_.reset();
  }
  void OnCommitment(const wisdom::CommitmentMessage& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (verbose_) {
      std::cerr << "robot " << m.sender << ": " << wisdom::CommitmentKindName(m.kind) << " to "
                << m.addressee << " (attempt " << m.attempt << ")\n";
    }
    kinds_.push_back({Clock::now(), m.kind});
  }

  /// When the taker and a receiver were first both relational since @p t0.
  std::optional<Clock::time_point> BothRelationalSince(Clock::time_point t0) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (both_since_ && *both_since_ >= t0) return both_since_;
    return std::nullopt;
  }
  bool AnyRelational() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [robot, r] : relational_) {
      if (r) return true;
    }
    return false;
  }
  /// Why the attempt begun at @p t0 did not establish, from its messages.
  std::string FailureReason(Clock::time_point t0) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::map<wisdom::CommitmentKind, int> n;
    for (const auto& [at, kind] : kinds_) {
      if (at >= t0) ++n[kind];
    }
    if (n[wisdom::CommitmentKind::kRequest] == 0) return "no_request";
    if (n[wisdom::CommitmentKind::kAccept] == 0) return "no_accept";
    if (n[wisdom::CommitmentKind::kConfirm] == 0) return "no_confirm";
    if (n[wisdom::CommitmentKind::kCommitted] < 2) return "no_committed";
    return "not_relational";
  }
  double OneSidedMaxS() {
    std::lock_guard<std::mutex> lock(mutex_);
    double max = one_sided_max_s_;
    if (one_sided_since_) max = std::max(max, bench::Seconds(Clock::now() - *one_sided_since_));
    return max;
  }

 private:
  const bool verbose_;
  std::mutex mutex_;
  std::map<int, std::string> behavior_;
  std::map<int, bool> relational_;
  std::optional<Clock::time_point> one_sided_since_;
  std::optional<Clock::time_point> both_since_;
  double one_sided_max_s_ = 0.0;
  std::vector<std::pair<Clock::time_point, wisdom::CommitmentKind>> kinds_;
};

// The team lab for the length of the run.
class TeamLab {
 public:
  TeamLab(int robots, int loss) : name_("cb" + std::to_string(getpid() % 100000)) {
    testing::Subprocess up({Script(), "up", name_, std::to_string(robots), std::to_string(loss)});
    if (up.Wait(std::chrono::seconds(60)) != 0) {
      throw std::runtime_error("deploy/netns/team-lab.sh up failed (are you root?)");
    }
  }
  ~TeamLab() {
    testing::Subprocess down({Script(), "down", name_});
    down.Wait(std::chrono::seconds(60));
  }
  TeamLab(const TeamLab&) = delete;
  TeamLab& operator=(const TeamLab&) = delete;

  /// Moves this thread (the process' only one so far) into the hub: the DDS
  /// participant and every child started from here live there.
  void EnterHub() const {
    const std::string path = "/var/run/netns/" + name_ + "_hub";
    const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
      throw std::runtime_error("cannot enter " + path + " (needs CAP_SYS_ADMIN)");
    }
    close(fd);
  }
  /// @p argv run in robot @p robot's namespace (robots count from 0, the lab's from 1).
  std::vector<std::string> InRobot(int robot, std::vector<std::string> argv) const {
    argv.insert(argv.begin(), {"ip", "netns", "exec", name_ + "_" + std::to_string(robot + 1)});
    return argv;
  }

 private:
  static std::string Script() {
    return std::string(PETREL_SOURCE_DIR) + "/deploy/netns/team-lab.sh";
  }
  std::string name_;
};

int Run(const BenchOptions& o) {
  if (o.kind != "static") {
    throw std::runtime_error("--kind " + o.kind +
                             ": only the static pass is measured so far (expected static)");
  }
  if (!o.netns && o.loss != 0) {
    throw std::runtime_error("--loss needs the namespaces (drop it, or leave out --no-netns)");
  }
  std::optional<TeamLab> lab;
  if (o.netns) {
    lab.emplace(o.robots, o.loss);
    lab->EnterHub();
  }
  const std::string transport = o.netns ? "udp" : "shm";
  const int keeper = o.robots >= 3 ? 0 : -1;  // two robots: both field players

  std::vector<std::unique_ptr<testing::Subprocess>> children;
  children.push_back(std::make_unique<testing::Subprocess>(std::vector<std::string>{
      Bin(o.bin, "simworld"), "--robots", std::to_string(o.robots), "--camera", "synthetic",
      "--rtf", "1", "--domain", std::to_string(o.domain), "--transport", transport, "--sensor-hz",
      "50", "--ball", o.robots == 2 ? "-4.0,0.5" : "-3.5,0.5"}));
  testing::Subprocess poses(
      {Bin(o.bin, "simworld"), "--robots", std::to_string(o.robots), "--print-start-poses"});
  for (int i = 0; i < o.robots; ++i) {
    const std::optional<std::string> line = poses.ReadLine(milliseconds(30000));
    if (!line) throw std::runtime_error("simworld --print-start-poses printed no pose");
    const json p = json::parse(*line);
    const json& pose = p.at("pose");
    const int robot = p.at("robot").get<int>();
    std::vector<std::string> argv = {Bin(o.bin, "petrel-robot"),
                                     "--sim",
                                     "--domain",
                                     std::to_string(o.domain),
                                     "--transport",
                                     transport,
                                     "--team",
                                     p.at("team"),
                                     "--robot",
                                     std::to_string(robot),
                                     "--start-pose",
                                     std::to_string(pose[0].get<double>()) + "," +
                                         std::to_string(pose[1].get<double>()) + "," +
                                         std::to_string(pose[2].get<double>()),
                                     "--team-size",
                                     std::to_string(o.robots),
                                     "--goalkeeper",
                                     std::to_string(keeper),
                                     "--report",
                                     "0"};
    if (lab) argv = lab->InRobot(robot, argv);
    children.push_back(std::make_unique<testing::Subprocess>(argv));
  }

  comms::ParticipantConfig pc;
  pc.domain_id = o.domain;
  pc.team = "refbox";
  pc.transport = o.netns ? comms::Transport::kUdp : comms::Transport::kSharedMemory;
  pc.name = "commitment_bench";
  auto participant = comms::Participant::Create(pc);
  auto referee = participant->CreateWriter<wisdom::RefereeCommand>();
  Observations seen(o.verbose);
  auto commitments = participant->CreateReader<wisdom::CommitmentMessage>({"cyan", -1});
  commitments->SetListener([&](const wisdom::CommitmentMessage& m) { seen.OnCommitment(m); });
  auto infos = participant->CreateReader<wisdom::WorldInfo>({"cyan", -1});
  infos->SetListener([&](const wisdom::WorldInfo& w) { seen.OnWorldInfo(w); });
  if (!referee->WaitForReaders(o.robots, milliseconds(120000))) {
    throw std::runtime_error("the robots did not join the referee topic within 120 s");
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

  std::vector<double> establish_s;
  std::map<std::string, int> failed;
  send(wisdom::RefereeCommandKind::kFirstHalf);
  for (int attempt = 0; attempt < o.attempts; ++attempt) {
    send(wisdom::RefereeCommandKind::kStop);
    // Every robot out of the last attempt (bounded: the timers end it).
    for (int i = 0; i < 50 && seen.AnyRelational(); ++i) pause(0.1);
    pause(1.0);
    const Clock::time_point foul_at = send(wisdom::RefereeCommandKind::kFreeKick, "cyan");
    std::optional<Clock::time_point> both;
    while (!both && Clock::now() - foul_at < kAttemptWindow) {
      pause(0.02);
      both = seen.BothRelationalSince(foul_at);
    }
    if (both) {
      establish_s.push_back(bench::Seconds(*both - foul_at));
      pause(0.5);
    } else {
      ++failed[seen.FailureReason(foul_at)];
    }
  }
  send(wisdom::RefereeCommandKind::kStop);
  pause(3.0);  // the last teardown counts for one_sided too
  send(wisdom::RefereeCommandKind::kEndGame);
  for (auto& c : children) c->Terminate();

  const wisdom::CommitmentTimers timers;
  json out{{"kind", o.kind},
           {"robots", o.robots},
           {"attempts", o.attempts},
           {"loss", o.loss / 100.0},
           {"netns", o.netns},
           {"established", establish_s.size()},
           {"failed", failed},
           {"one_sided_max_s", seen.OneSidedMaxS()},
           {"one_sided_bound_s", wisdom::ToSeconds(timers.committed_wait) + 1.0 + 0.1},
           {"establish_p50_s", Percentile(establish_s, 0.5)},
           {"establish_p99_s", Percentile(establish_s, 0.99)}};
  std::cout << (o.json ? out.dump() : out.dump(2)) << std::endl;
  return 0;
}

}  // namespace
}  // namespace petrel

int main(int argc, char** argv) {
  CLI::App app{
      "commitment_bench: static-pass commitment attempts between petrel-robot processes over DDS, "
      "with packet loss in network namespaces (docs/measurements-robot.md)"};
  petrel::BenchOptions o;
  app.add_option("--kind", o.kind, "static (the dynamic pass is not measured yet)")
      ->check(CLI::IsMember({"static", "dynamic"}));
  app.add_option("--robots", o.robots, "robots of the team (2-5; 3 or more: robot 0 keeps goal)")
      ->check(CLI::Range(2, 5));
  app.add_option("--attempts", o.attempts, "commitment attempts")->check(CLI::Range(1, 100000));
  app.add_option("--loss", o.loss, "percent of robot-to-robot packets dropped (0-100)")
      ->check(CLI::Range(0, 100));
  app.add_option("--domain", o.domain, "DDS domain of its own")->check(CLI::Range(0, 232));
  app.add_option("--bin", o.bin, "where simworld and petrel-robot are (default: the build's bin)");
  bool no_netns = false;
  app.add_flag("--no-netns", no_netns, "no namespaces, no loss: shared memory on this host");
  app.add_flag("--json", o.json, "one JSON line");
  app.add_flag("--verbose", o.verbose, "print every behaviour change and message on stderr");
  CLI11_PARSE(app, argc, argv);
  o.netns = !no_netns;
  if (o.netns && geteuid() != 0) {
    // 77: what ctest takes for "skipped" (the suite's short run).
    std::cerr << "commitment_bench: skipped: the network namespaces need root; run as root, or "
                 "with --no-netns (no loss)\n";
    return 77;
  }
  try {
    return petrel::Run(o);
  } catch (const std::exception& e) {
    std::cerr << "commitment_bench: error: " << e.what() << "\n";
    return 2;
  }
}
