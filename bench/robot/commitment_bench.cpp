// commitment_bench: the commitment protocol between robot processes over real
// DDS, with packet loss below DDS.
//
// It builds a team lab (deploy/netns/team-lab.sh: one network namespace per
// robot, a hub joining them, LOSS % of every robot-to-robot UDP packet dropped
// at the receiver, discovery included), moves itself into the hub, starts
// simworld there (the robots' devices; the hub's traffic is not dropped) and
// one petrel-robot --sim per robot namespace, and is the referee box. Each
// attempt of the static pass (--kind static: 2.5.1, 3.4.1) is
//
//     STOP -> our FREEKICK -> the taker's REQUEST ... both committed or not
//          -> (established: half a second in the relational behaviours) -> STOP
//
// and the world needs no scripting between attempts: the ball lies where the
// taker and the receiver see it (simworld --ball), the game never starts, so
// nobody kicks and every attempt begins from the same set piece. An attempt
// of the dynamic pass (--kind dynamic: 3.4.2, the short pass after a dropped
// ball) is
//
//     STOP -> DROPPED BALL -> START -> the attacker catches the ball, REQUEST
//          ... both committed or not -> (half a second) -> STOP
//
// where the ball lies (the pass is stopped before the kick, so it stays near
// the robots): a new dropped ball opens a new short pass (ShortPassConditionsOK).
//
// --crash puts a crash attempt before every attempt: the victim (R1 or R2 in
// turn) is killed with SIGKILL at one of the protocol's steps (kCrashStepNames,
// in turn), the survivor must leave its relational behaviour within
// one_sided_bound_s, and the victim is restarted; the ordinary attempt after
// it shows whether the two commit again.
//
// From the hub it sees every robot's commitment messages and WorldInfo (its
// behaviour, published at once when it changes) and reports:
//  - established: both the taker (BehaviorFoulTaker) and a receiver
//    (BehaviorFoulReceiver) were in their relational behaviours at once within
//    kAttemptWindow of the FREEKICK; establish_p50_s / _p99_s from FREEKICK to
//    that moment (the taker's 3 s collection window included);
//  - failed: why not, from the messages of the attempt (no_request,
//    no_accept, no_confirm, no_committed, not_relational), or no_team: the
//    robots did not hear each other within kTeamWait at STOP before it
//    (team_wait_max_s: the longest wait for that, discovery under loss);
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
#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include "bench_common.h"
#include "petrel/comms/participant.h"
#include "petrel/referee/match_rules.h"
#include "petrel/services/log.h"
#include "petrel/wisdom/commitment.h"
#include "petrel/wisdom/roles.h"

namespace petrel {
namespace {

using bench::Bin;
using bench::Clock;
using bench::Percentile;
using nlohmann::json;
using std::chrono::milliseconds;

constexpr std::chrono::seconds kAttemptWindow{8};
// How long an attempt waits at STOP for the team to form (TeamFormed).
constexpr std::chrono::seconds kTeamWait{20};

// The relational behaviours of R1 and R2 in each kind of pass.
struct PassKind {
  const char* taker;
  const char* receiver;
  bool confirm;  ///< the static pass has a CONFIRM (step 4); the dynamic one commits at once
};
PassKind PassKindOf(const std::string& kind) {
  if (kind == "dynamic") return {"BehaviorDynamicPassTaker", "BehaviorDynamicPassReceiver", false};
  return {"BehaviorFoulTaker", "BehaviorFoulReceiver", true};
}

struct BenchOptions {
  std::string kind = "static";
  int robots = 2;
  int attempts = 20;
  int loss = 0;  ///< percent, 0..100
  int domain = 155;
  bool netns = true;
  std::string bin;
  bool json = false;
  bool verbose = false;          ///< every behaviour change and message on stderr
  bool crash = false;            ///< every attempt kills a robot at a protocol step (2 robots)
  int crash_first = 0;           ///< the first crash case (step and victim), 0..15
  double min_established = 0.0;  ///< below this fraction established, exit 1
  int progress = 0;              ///< every this many attempts, the figures so far on stderr
};

// Where a crash attempt kills its victim: the protocol's steps of 2.5.1 as the
// hub sees them (the message that ends the step has gone out), then inside
// the relational behaviours.
constexpr int kCrashSteps = 8;
const char* const kCrashStepNames[kCrashSteps] = {"1 REQUEST sent",
                                                  "2 ACCEPT sent",
                                                  "3 R1 collecting (ACCEPT + 1.5 s)",
                                                  "4 CONFIRM sent",
                                                  "5 R2 COMMITTED sent",
                                                  "6 R1 COMMITTED sent",
                                                  "7 both relational",
                                                  "8 committed 0.5 s (mid-pass, before the kick)"};

// Whether @p m ends crash step @p step (1-based), for the steps a message ends.
bool EndsStep(int step, const wisdom::CommitmentMessage& m) {
  using wisdom::CommitmentKind;
  switch (step) {
    case 1: return m.kind == CommitmentKind::kRequest;
    case 2: return m.kind == CommitmentKind::kAccept;
    case 4: return m.kind == CommitmentKind::kConfirm;
    case 5: return m.kind == CommitmentKind::kCommitted && m.sender != m.requester;
    case 6: return m.kind == CommitmentKind::kCommitted && m.sender == m.requester;
    default: return false;
  }
}
bool StepEndsWithMessage(int step) {
  return step == 1 || step == 2 || step == 4 || step == 5 || step == 6;
}

// What arrived and when, from the DDS threads.
class Observations {
 public:
  Observations(PassKind kind, bool verbose) : kind_(kind), verbose_(verbose) {}
  void OnWorldInfo(const wisdom::WorldInfo& w) {
    std::lock_guard<std::mutex> lock(mutex_);
    const Clock::time_point now = Clock::now();
    if (verbose_ && behavior_[w.robot] != w.behavior) {
      spdlog::info("robot {}: {} / {}", w.robot, w.role, w.behavior);
    }
    const bool relational = w.behavior == kind_.taker || w.behavior == kind_.receiver;
    behavior_[w.robot] = w.behavior;
    role_[w.robot] = w.role;
    relational_[w.robot] = relational;
    last_info_[w.robot] = now;
    UpdateSides(now);
  }
  void OnCommitment(const wisdom::CommitmentMessage& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (verbose_) {
      spdlog::info("robot {}: {} to {} (attempt {})", m.sender, wisdom::CommitmentKindName(m.kind),
                   m.addressee, m.attempt);
    }
    messages_.push_back({Clock::now(), m});
    if (hook_) hook_(m);
  }
  /// Runs @p hook on the DDS thread for every commitment message from now on,
  /// as it arrives (a crash kills from there, at once); nullptr: none.
  void SetMessageHook(std::function<void(const wisdom::CommitmentMessage&)> hook) {
    std::lock_guard<std::mutex> lock(mutex_);
    hook_ = std::move(hook);
  }
  /// Whether every robot heard of has a role of its own (a restarted robot
  /// that does not see its teammates yet takes a role one of them holds).
  bool RolesDistinct() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::set<std::string> roles;
    for (const auto& [robot, role] : role_) roles.insert(role);
    return roles.size() == role_.size();
  }

  /// Whether the @p robots robots form a team: each publishes a role and
  /// exactly one of them RoleAttacker. At STOP the roles are live and every
  /// robot sees the ball, so two attackers mean two robots that do not hear
  /// each other yet (discovery under loss, a restart).
  bool TeamFormed(int robots) {
    std::lock_guard<std::mutex> lock(mutex_);
    int attackers = 0, with_role = 0;
    for (const auto& [robot, role] : role_) {
      with_role += role.empty() ? 0 : 1;
      attackers += role == wisdom::RoleName(wisdom::Role::kAttacker) ? 1 : 0;
    }
    return with_role == robots && attackers == 1;
  }

  /// A robot that was killed: what it last said no longer counts.
  void Forget(int robot) {
    std::lock_guard<std::mutex> lock(mutex_);
    behavior_.erase(robot);
    role_.erase(robot);
    relational_.erase(robot);
    last_info_.erase(robot);
    UpdateSides(Clock::now());
  }
  /// Whether @p robot published its WorldInfo at or after @p t.
  bool InfoSince(int robot, Clock::time_point t) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = last_info_.find(robot);
    return it != last_info_.end() && it->second >= t;
  }
  bool IsRelational(int robot) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = relational_.find(robot);
    return it != relational_.end() && it->second;
  }
  /// The requester (R1) and its partner (R2) of the attempt begun at @p t0,
  /// as far as its messages tell (-1: not known yet).
  std::pair<int, int> Pair(Clock::time_point t0) {
    std::lock_guard<std::mutex> lock(mutex_);
    int r1 = -1, r2 = -1;
    for (const auto& [at, m] : messages_) {
      if (at < t0) continue;
      if (m.kind == wisdom::CommitmentKind::kRequest && r1 < 0) r1 = m.sender;
      if (m.kind == wisdom::CommitmentKind::kAccept && r2 < 0) r2 = m.sender;
      if (m.kind == wisdom::CommitmentKind::kConfirm) r2 = m.addressee;
    }
    return {r1, r2};
  }
  /// When crash step @p step (1-based, kCrashStepNames) of the attempt begun
  /// at @p t0 was reached, if it was.
  std::optional<Clock::time_point> StepReached(int step, Clock::time_point t0) {
    using wisdom::CommitmentKind;
    if (step == 3 || step == 8) {
      const auto before = StepReached(step - 1, t0);
      const Clock::duration wait = step == 3 ? milliseconds(1500) : milliseconds(500);
      if (before && Clock::now() >= *before + wait) return *before + wait;
      return std::nullopt;
    }
    if (step == 7) return BothRelationalSince(t0);
    const auto [r1, r2] = Pair(t0);
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [at, m] : messages_) {
      if (at < t0) continue;
      if ((step == 1 && m.kind == CommitmentKind::kRequest) ||
          (step == 2 && m.kind == CommitmentKind::kAccept) ||
          (step == 4 && m.kind == CommitmentKind::kConfirm) ||
          (step == 5 && m.kind == CommitmentKind::kCommitted && m.sender == r2) ||
          (step == 6 && m.kind == CommitmentKind::kCommitted && m.sender == r1)) {
        return at;
      }
    }
    return std::nullopt;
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
    for (const auto& [at, m] : messages_) {
      if (at >= t0) ++n[m.kind];
    }
    if (n[wisdom::CommitmentKind::kRequest] == 0) return "no_request";
    if (n[wisdom::CommitmentKind::kAccept] == 0) return "no_accept";
    if (kind_.confirm && n[wisdom::CommitmentKind::kConfirm] == 0) return "no_confirm";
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
  // One-sided and both-relational intervals, after a change at @p now.
  void UpdateSides(Clock::time_point now) {
    int in = 0;
    bool taker = false, receiver = false;
    for (const auto& [robot, r] : relational_) {
      in += r ? 1 : 0;
      taker |= behavior_[robot] == kind_.taker;
      receiver |= behavior_[robot] == kind_.receiver;
    }
    if (in == 1 && !one_sided_since_) one_sided_since_ = now;
    if (in != 1 && one_sided_since_) {
      one_sided_max_s_ = std::max(one_sided_max_s_, bench::Seconds(now - *one_sided_since_));
      one_sided_since_.reset();
    }
    if (taker && receiver && !both_since_) both_since_ = now;
    if (!(taker && receiver)) both_since_.reset();
  }

  const PassKind kind_;
  const bool verbose_;
  std::mutex mutex_;
  std::map<int, std::string> behavior_;
  std::map<int, bool> relational_;
  std::optional<Clock::time_point> one_sided_since_;
  std::optional<Clock::time_point> both_since_;
  double one_sided_max_s_ = 0.0;
  std::map<int, std::string> role_;
  std::map<int, Clock::time_point> last_info_;
  std::function<void(const wisdom::CommitmentMessage&)> hook_;
  std::vector<std::pair<Clock::time_point, wisdom::CommitmentMessage>> messages_;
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
  if (o.crash && (o.robots != 2 || o.kind != "static")) {
    throw std::runtime_error(
        "--crash needs --kind static --robots 2 (R1 and R2 of 2.5.1's seven steps)");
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

  std::vector<std::string> world_argv{Bin(o.bin, "simworld"),
                                      "--robots",
                                      std::to_string(o.robots),
                                      "--camera",
                                      "synthetic",
                                      "--rtf",
                                      "1",
                                      "--domain",
                                      std::to_string(o.domain),
                                      "--transport",
                                      transport,
                                      "--sensor-hz",
                                      "50",
                                      "--ball",
                                      o.robots == 2 ? "-4.0,0.5" : "-3.5,0.5"};
  // Nobody reads the world's and the robots' stdout for the hour a long run
  // lasts: a full pipe would block them (the world's 5 s log lines filled it
  // after about an hour; the robots then lost its clock and left).
  testing::Subprocess world(world_argv, {}, testing::Subprocess::Output::kDiscard);
  // How each robot is started (and restarted after a crash), by robot number.
  std::vector<std::vector<std::string>> robot_argv(static_cast<std::size_t>(o.robots));
  testing::Subprocess poses(
      {Bin(o.bin, "simworld"), "--robots", std::to_string(o.robots), "--print-start-poses"});
  for (int i = 0; i < o.robots; ++i) {
    const std::optional<std::string> line = poses.ReadLine(milliseconds(30000));
    if (!line) throw std::runtime_error("simworld --print-start-poses printed no pose");
    const json p = json::parse(*line);
    const json& pose = p.at("pose");
    const int robot = p.at("robot").get<int>();
    if (robot < 0 || robot >= o.robots) throw std::runtime_error("simworld: robot out of range");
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
    robot_argv[static_cast<std::size_t>(robot)] = lab ? lab->InRobot(robot, argv) : argv;
  }
  std::vector<std::unique_ptr<testing::Subprocess>> robots;
  for (const auto& argv : robot_argv) {
    robots.push_back(std::make_unique<testing::Subprocess>(
        argv, std::map<std::string, std::string>{}, testing::Subprocess::Output::kDiscard));
  }

  comms::ParticipantConfig pc;
  pc.domain_id = o.domain;
  pc.team = "refbox";
  pc.transport = o.netns ? comms::Transport::kUdp : comms::Transport::kSharedMemory;
  pc.name = "commitment_bench";
  auto participant = comms::Participant::Create(pc);
  auto referee = participant->CreateWriter<wisdom::RefereeCommand>();
  const bool dynamic = o.kind == "dynamic";
  Observations seen(PassKindOf(o.kind), o.verbose);
  auto commitments = participant->CreateReader<wisdom::CommitmentMessage>({"cyan", -1});
  commitments->SetListener([&](const wisdom::CommitmentMessage& m) { seen.OnCommitment(m); });
  auto infos = participant->CreateReader<wisdom::WorldInfo>({"cyan", -1});
  infos->SetListener([&](const wisdom::WorldInfo& w) { seen.OnWorldInfo(w); });
  // The bench is the referee: the dynamic pass is played, and over hundreds of
  // attempts the ball drifts and once in a while goes in or out, where no
  // dropped ball can reach it (every later attempt failed as no_request). As a
  // referee would, the bench has the world put it on the dropped-ball spot the
  // rules give (referee::RestartSpots).
  auto truth = participant->CreateReader<comms::GroundTruth>();
  auto placement = participant->CreateWriter<comms::BallPlacement>();
  std::uint64_t placements = 0;
  auto ball_back_in = [&] {
    const std::optional<comms::GroundTruth> now = truth->TakeLatest();
    if (!now) return;
    const wisdom::FieldGeometry field;
    if (!referee::ScoringTeam(field, now->ball) && !referee::BallLeftField(field, now->ball)) {
      return;
    }
    comms::BallPlacement p;
    p.sequence_number = ++placements;
    p.stamp = now->sim_time;
    p.position =
        referee::RestartSpots{field}.DroppedBall({now->ball.position[0], now->ball.position[1]});
    placement->Write(p);
  };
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

  const wisdom::CommitmentTimers timers;
  const double bound_s = wisdom::ToSeconds(timers.committed_wait) + 1.0 + 0.1;
  std::vector<double> establish_s;
  std::map<std::string, int> failed;
  double team_wait_max_s = 0.0;
  // One attempt: STOP, our FREEKICK (static) or DROPPED BALL and START
  // (dynamic), established or why not. @p at_step, if given, runs while the
  // attempt waits (a crash attempt kills from there).
  auto attempt = [&](const std::function<void(Clock::time_point)>& at_step) {
    send(wisdom::RefereeCommandKind::kStop);
    // Every robot out of the last attempt (bounded: the timers end it).
    for (int i = 0; i < 50 && seen.AnyRelational(); ++i) pause(0.1);
    pause(1.0);
    // The pass conditions include a team whose robots hear each other; loss
    // slows discovery at the start and after a restart. Waited for (the wait
    // is reported), an attempt without it fails as no_team.
    const Clock::time_point wait_from = Clock::now();
    while (!seen.TeamFormed(o.robots) && Clock::now() - wait_from < kTeamWait) pause(0.05);
    team_wait_max_s = std::max(team_wait_max_s, bench::Seconds(Clock::now() - wait_from));
    if (!seen.TeamFormed(o.robots)) {
      ++failed["no_team"];
      return;
    }
    Clock::time_point foul_at;
    if (dynamic) {
      ball_back_in();
      send(wisdom::RefereeCommandKind::kDropBall);
      pause(2.0);  // everyone keeps its distance from the ball
      foul_at = send(wisdom::RefereeCommandKind::kStart);
    } else {
      foul_at = send(wisdom::RefereeCommandKind::kFreeKick, "cyan");
    }
    if (at_step) {
      at_step(foul_at);
      return;
    }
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
  };

  json kills = json::array();
  double survivor_max_s = 0.0;
  int rejoined = 0;
  // A crash attempt: wait for the step, SIGKILL the victim (the taker, R1, on
  // even rounds; the receiver, R2, on odd ones), time how long the survivor
  // stays in its relational behaviour, restart the victim, wait for it to be
  // back on the bus; the next (ordinary) attempt tells whether it commits again.
  auto crash = [&](int step, bool kill_requester, Clock::time_point foul_at) {
    json k{{"step", kCrashStepNames[step - 1]}, {"victim", kill_requester ? "R1" : "R2"}};
    // A step a message ends is killed on the DDS thread the moment the hub has
    // the message (the partner, as fast, may have answered already: the robots
    // decide a message as it arrives, in under a millisecond); the others from
    // here, within 10 ms.
    std::mutex shot_mutex;
    int victim = -1, survivor = -1;
    Clock::time_point killed_at;
    auto shoot = [&](int requester) {                       // under shot_mutex
      victim = kill_requester ? requester : 1 - requester;  // two robots: 0 and 1
      survivor = 1 - victim;
      kill(-robots[static_cast<std::size_t>(victim)]->pid(), SIGKILL);
      killed_at = Clock::now();
    };
    if (StepEndsWithMessage(step)) {
      seen.SetMessageHook([&](const wisdom::CommitmentMessage& m) {
        std::lock_guard<std::mutex> lock(shot_mutex);
        if (victim < 0 && EndsStep(step, m)) shoot(m.requester);
      });
    }
    for (bool done = false; !done && Clock::now() - foul_at < kAttemptWindow;) {
      pause(0.01);
      std::lock_guard<std::mutex> lock(shot_mutex);
      if (victim >= 0) {
        done = true;
      } else if (!StepEndsWithMessage(step) && seen.StepReached(step, foul_at)) {
        const int r1 = seen.Pair(foul_at).first;
        if (r1 >= 0) shoot(r1);
        done = true;
      }
    }
    seen.SetMessageHook(nullptr);
    if (victim < 0) {
      k["reached"] = false;  // lost messages: the step never came
      kills.push_back(k);
      return;
    }
    robots[static_cast<std::size_t>(victim)]->Kill();  // reaped
    seen.Forget(victim);
    // The survivor: out of its relational behaviour within the bound (watched a
    // second longer than the bound).
    double relational_s = 0.0;
    while (Clock::now() - killed_at < std::chrono::duration<double>(bound_s + 1.0)) {
      if (seen.IsRelational(survivor)) relational_s = bench::Seconds(Clock::now() - killed_at);
      pause(0.01);
    }
    survivor_max_s = std::max(survivor_max_s, relational_s);
    robots[static_cast<std::size_t>(victim)] = std::make_unique<testing::Subprocess>(
        robot_argv[static_cast<std::size_t>(victim)], std::map<std::string, std::string>{},
        testing::Subprocess::Output::kDiscard);
    const Clock::time_point restarted_at = Clock::now();
    bool back = false;
    while (!back && Clock::now() - restarted_at < std::chrono::seconds(60)) {
      pause(0.05);
      // Back: on the bus, and the team sees it (no two robots in one role).
      back = seen.InfoSince(victim, restarted_at) && seen.RolesDistinct();
    }
    rejoined += back ? 1 : 0;
    k["reached"] = true;
    k["survivor_relational_s"] = relational_s;
    k["rejoin_s"] = back ? json(bench::Seconds(Clock::now() - restarted_at)) : json(nullptr);
    kills.push_back(k);
  };

  // The run's figures after @p attempts_done ordinary attempts.
  const auto figures = [&](int attempts_done) {
    json out{{"kind", o.kind},
             {"robots", o.robots},
             {"attempts", attempts_done},
             {"loss", o.loss / 100.0},
             {"netns", o.netns},
             {"established", establish_s.size()},
             {"failed", failed},
             {"one_sided_max_s", seen.OneSidedMaxS()},
             {"one_sided_bound_s", bound_s},
             {"establish_p50_s", Percentile(establish_s, 0.5)},
             {"establish_p99_s", Percentile(establish_s, 0.99)},
             {"team_wait_max_s", team_wait_max_s}};
    if (o.crash) {
      out["crashes"] = kills;
      out["crash_survivor_max_s"] = survivor_max_s;
      out["crash_rejoined"] = rejoined;
    }
    return out;
  };

  send(wisdom::RefereeCommandKind::kFirstHalf);
  // Attempts done of those asked for, with the time left (a crash attempt
  // goes with the ordinary one after it).
  services::Progress progress("attempts", static_cast<std::uint64_t>(o.attempts));
  for (int a = 0; a < o.attempts; ++a) {
    if (o.crash) {
      const int c = a + o.crash_first;
      const int step = c % kCrashSteps + 1;
      const bool kill_requester = (c / kCrashSteps) % 2 == 0;
      attempt([&](Clock::time_point foul_at) { crash(step, kill_requester, foul_at); });
    }
    attempt(nullptr);
    progress.Update(static_cast<std::uint64_t>(a + 1),
                    std::to_string(establish_s.size()) + " established");
    if (o.progress > 0 && (a + 1) % o.progress == 0 && a + 1 < o.attempts) {
      // A long run's figures so far (the same keys), so a run cut short still says something.
      spdlog::info("figures so far {}", figures(a + 1).dump());
    }
  }
  send(wisdom::RefereeCommandKind::kStop);
  pause(3.0);  // the last teardown counts for one_sided too
  send(wisdom::RefereeCommandKind::kEndGame);
  for (auto& r : robots) r->Terminate();
  world.Terminate();

  const json out = figures(o.attempts);
  std::cout << (o.json ? out.dump() : out.dump(2)) << std::endl;

  // The protocol's guarantees: a broken one is a failed run (after the figures).
  int reached = 0;
  for (const json& k : kills) reached += k.at("reached").get<bool>() ? 1 : 0;
  std::vector<std::string> broken;
  if (seen.OneSidedMaxS() > bound_s) broken.push_back("one_sided_max_s above one_sided_bound_s");
  if (survivor_max_s > bound_s) broken.push_back("a crash survivor stayed committed too long");
  if (rejoined < reached) broken.push_back("a restarted robot did not come back");
  if (static_cast<double>(establish_s.size()) < o.min_established * o.attempts) {
    broken.push_back("established below --min-established");
  }
  for (const std::string& b : broken) spdlog::error("{}", b);
  return broken.empty() ? 0 : 1;
}

}  // namespace
}  // namespace petrel

int main(int argc, char** argv) {
  petrel::services::InitLogging("commitment_bench");
  CLI::App app{
      "commitment_bench: commitment attempts between petrel-robot processes over DDS, "
      "with packet loss in network namespaces (docs/measurements-robot.md)"};
  petrel::services::AddLogOptions(&app);
  petrel::BenchOptions o;
  app.add_option(
         "--kind", o.kind,
         "static (a free kick, 2.5.1) or dynamic (a short pass after a dropped ball, 3.4.2)")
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
  app.add_option("--progress", o.progress,
                 "every N attempts, the figures so far (JSON) in the log on stderr")
      ->check(CLI::Range(1, 100000));
  app.add_flag("--crash", o.crash,
               "before every attempt, a crash attempt: SIGKILL R1 or R2 at one of the protocol's "
               "steps (in turn), restart it (2 robots)");
  app.add_option("--crash-first", o.crash_first,
                 "with --crash: the first case (0-7: R1 killed at step 1-8; 8-15: R2)")
      ->check(CLI::Range(0, 15));
  app.add_option("--min-established", o.min_established,
                 "exit 1 when fewer attempts than this fraction were established (0-1)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--verbose", o.verbose, "log every behaviour change and message (stderr)");
  CLI11_PARSE(app, argc, argv);
  o.netns = !no_netns;
  if (o.netns && geteuid() != 0) {
    // 77: what ctest takes for "skipped" (the suite's short run).
    spdlog::warn(
        "skipped: the network namespaces need root; run as root, or with --no-netns (no loss)");
    return 77;
  }
  try {
    return petrel::Run(o);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
