#include "scenario_match.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "petrel/robot/team_inputs.h"

namespace petrel::scenarios {

using wisdom::Seconds;

std::string FieldPlayerManifest() {
  return std::string(PETREL_SOURCE_DIR) + "/cortex/nets/team/robot.yaml";
}
std::string KeeperManifest() {
  return std::string(PETREL_SOURCE_DIR) + "/cortex/nets/team/keeper.yaml";
}

struct ScenarioMatch::Robot {
  int number = 0;
  std::unique_ptr<robot::RobotCore> core;
};

namespace {

std::vector<int> Numbers(const MatchConfig& c) {
  std::vector<int> n;
  for (const RobotSpec& r : c.robots) n.push_back(r.robot);
  return n;
}

}  // namespace

ScenarioMatch::ScenarioMatch(MatchConfig config)
    : config_(std::move(config)),
      world_(config_.world),
      channel_(config_.channel, Numbers(config_)) {
  int keeper = -1;
  for (const RobotSpec& s : config_.robots) {
    if (s.keeper) keeper = s.robot;
  }
  for (const RobotSpec& s : config_.robots) {
    robot::RobotCoreConfig c;
    c.world.team = config_.team;
    c.world.robot = s.robot;
    c.world.team_size = static_cast<int>(config_.robots.size());
    c.world.goalkeeper = keeper;
    c.world.field = config_.world.field;
    c.world.rules = config_.world.rules;
    c.world.commitment = config_.timers;
    c.world.we_want_long_pass = config_.we_want_long_pass;
    for (const RobotSpec& o : config_.robots) c.world.start_positions[o.robot] = o.start;
    c.manifest = s.keeper ? KeeperManifest() : FieldPlayerManifest();
    c.external_actions = robot::RobotCore::ExternalActionsOf(c.manifest);
    auto r = std::make_unique<Robot>();
    r->number = s.robot;
    r->core = std::make_unique<robot::RobotCore>(std::move(c), &clock_);
    robots_.push_back(std::move(r));
    world_.AddRobot(s.robot, s.pose, s.start);
    samples_[s.robot];
  }
}

ScenarioMatch::~ScenarioMatch() = default;

robot::RobotCore& ScenarioMatch::core(int robot) {
  for (auto& r : robots_) {
    if (r->number == robot) return *r->core;
  }
  throw std::out_of_range("scenario: no robot " + std::to_string(robot));
}

void ScenarioMatch::Referee(wisdom::RefereeCommandKind kind, For target) {
  wisdom::RefereeCommand c;
  c.command = kind;
  c.target_team = target == For::kUs ? config_.team : target == For::kThem ? "magenta" : "";
  c.sequence = ++referee_sequence_;
  c.stamp = clock_.Now();
  for (auto& r : robots_) r->core->OnRefereeCommand(c);
}

void ScenarioMatch::TickRobot(Robot* r) {
  const wisdom::Time now = clock_.Now();
  for (const Envelope& e : channel_.Take(r->number, now)) {
    if (e.is_world_info) {
      r->core->OnWorldInfo(e.world_info);
    } else {
      r->core->OnCommitmentMessage(e.commitment);
    }
  }
  world_.Sense(r->number, now, r->core->mutable_own());
  const robot::RobotTick tick = r->core->Tick();
  channel_.Publish(tick.world_info, now);
  for (const wisdom::CommitmentMessage& m : tick.messages) {
    sent_.push_back({now, m});
    channel_.Publish(m, now);
  }
  const std::string action = tick.external.empty() ? "" : tick.external.front();
  if (tick.external.size() > 1) {
    std::ostringstream s;
    s << "t=" << wisdom::ToSeconds(now) << " robot " << r->number << ":";
    for (const std::string& a : tick.external) s << " " << a;
    conflicts_.push_back(s.str());
  }
  world_.Act(r->number, now, action, robot::TeamInputsOf(r->core->world(), tick), config_.dt);

  Sample sample;
  sample.t = now;
  sample.role = tick.role;
  sample.behavior = tick.behavior;
  for (const robot::MarkedAction& a : tick.actions) sample.actions.push_back(a.name);
  sample.body_action = action;
  const wisdom::Commitment& c = r->core->world().commitment();
  sample.commitment_role = c.role();
  sample.phase = c.phase();
  sample.partner = c.partner();
  sample.requester = c.requester();
  sample.attempt = c.attempt();
  sample.has_ball = world_.holder() == r->number;
  samples_[r->number].push_back(std::move(sample));
}

void ScenarioMatch::Step() {
  clock_.Advance(Seconds(config_.dt));
  for (auto& r : robots_) TickRobot(r.get());
  world_.Integrate(config_.dt);
  ball_.emplace_back(clock_.Now(), world_.ball());
  for (const auto& b : world_.bodies()) positions_[b->robot].push_back(b->pose.position());
}

double ScenarioMatch::ClosestBallApproach(int robot, wisdom::Time from, wisdom::Time to) const {
  double best = 1e9;
  const std::vector<wisdom::Vec2>& at = positions_.at(robot);
  for (std::size_t i = 0; i < ball_.size() && i < at.size(); ++i) {
    if (ball_[i].first < from || ball_[i].first > to) continue;
    best = std::min(best, wisdom::Distance(ball_[i].second, at[i]));
  }
  return best;
}

bool ScenarioMatch::RunFor(double seconds, const std::function<bool()>& done) {
  const int ticks = static_cast<int>(seconds / config_.dt + 0.5);
  for (int i = 0; i < ticks; ++i) {
    Step();
    if (done && done()) return true;
  }
  return false;
}

bool ScenarioMatch::Ran(int robot, const std::string& action) const {
  for (const Sample& s : samples(robot)) {
    if (std::find(s.actions.begin(), s.actions.end(), action) != s.actions.end()) return true;
  }
  return false;
}

bool ScenarioMatch::RanBehavior(int robot, const std::string& behavior) const {
  for (const Sample& s : samples(robot)) {
    if (s.behavior == behavior) return true;
  }
  return false;
}

double ScenarioMatch::FirstTime(int robot, const std::function<bool(const Sample&)>& pred) const {
  for (const Sample& s : samples(robot)) {
    if (pred(s)) return wisdom::ToSeconds(s.t);
  }
  return -1.0;
}

int ScenarioMatch::CountSent(int sender, wisdom::CommitmentKind kind) const {
  int n = 0;
  for (const SentMessage& m : sent_) n += m.message.sender == sender && m.message.kind == kind;
  return n;
}

wisdom::Duration ScenarioMatch::LongestOneSidedCommitment() const {
  wisdom::Duration longest{0};
  for (const auto& [robot, mine] : samples_) {
    wisdom::Time since{-1};
    for (std::size_t i = 0; i < mine.size(); ++i) {
      const Sample& s = mine[i];
      bool one_sided = false;
      if (s.phase == wisdom::CommitmentPhase::kCommitted) {
        one_sided = true;
        auto it = samples_.find(s.partner);
        // Samples of every robot are taken at the same ticks, in the same order.
        if (it != samples_.end() && i < it->second.size()) {
          const Sample& p = it->second[i];
          one_sided = !(p.phase == wisdom::CommitmentPhase::kCommitted && p.partner == robot &&
                        p.requester == s.requester && p.attempt == s.attempt);
        }
      }
      if (one_sided) {
        if (since.count() < 0) since = s.t;
        longest = std::max(longest, s.t - since);
      } else {
        since = wisdom::Time{-1};
      }
    }
  }
  return longest;
}

std::vector<std::string> ScenarioMatch::ActionFailures() const {
  std::vector<std::string> all;
  for (const auto& r : robots_) {
    for (const std::string& f : r->core->action_failures()) {
      all.push_back("robot " + std::to_string(r->number) + ": " + f);
    }
  }
  return all;
}

std::string ScenarioMatch::Trace(int robot) const {
  std::ostringstream out;
  const Sample* last = nullptr;
  for (const Sample& s : samples(robot)) {
    if (last == nullptr || s.role != last->role || s.behavior != last->behavior ||
        s.actions != last->actions || s.phase != last->phase) {
      out << "  t=" << wisdom::ToSeconds(s.t) << " " << s.role << "/" << s.behavior << " [";
      for (std::size_t i = 0; i < s.actions.size(); ++i) out << (i ? " " : "") << s.actions[i];
      out << "] " << wisdom::CommitmentPhaseName(s.phase);
      if (s.partner >= 0) out << " partner " << s.partner;
      out << (s.has_ball ? " ball" : "") << "\n";
    }
    last = &s;
  }
  return out.str();
}

}  // namespace petrel::scenarios
