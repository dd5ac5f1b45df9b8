#include "scenario_match.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace petrel::scenarios {

using wisdom::Seconds;

std::string FieldPlayerManifest() {
  return std::string(PETREL_SOURCE_DIR) + "/cortex/nets/team/robot.yaml";
}
std::string KeeperManifest() {
  return std::string(PETREL_SOURCE_DIR) + "/cortex/nets/team/keeper.yaml";
}
std::string BaselineFieldPlayerManifest() {
  return std::string(PETREL_SOURCE_DIR) + "/cortex/nets/baseline/robot.yaml";
}
std::string BaselineKeeperManifest() {
  return std::string(PETREL_SOURCE_DIR) + "/cortex/nets/baseline/keeper.yaml";
}

struct ScenarioMatch::Robot {
  int number = 0;
  std::unique_ptr<robot::Robot> robot;
};

namespace {

// The bodies' constants the world's robots have.
atlas::BodyConfig BodyOf(const WorldParams& w) {
  atlas::BodyConfig b;
  b.base = w.base;
  b.hold_distance = w.hold_distance;
  b.kick_max_speed = w.kick_max_speed;
  b.ball_deceleration = w.deceleration;
  b.navigator.robot_radius = w.robot_radius;
  return b;
}

}  // namespace

ScenarioMatch::ScenarioMatch(MatchConfig config)
    : config_(std::move(config)),
      world_(config_.world, &clock_),
      network_(config_.channel, &clock_) {
  int keeper = -1;
  for (const RobotSpec& s : config_.robots) {
    if (s.keeper) keeper = s.robot;
  }
  for (const RobotSpec& s : config_.robots) {
    robot::RobotSetup setup;
    wisdom::WorldModelConfig& c = setup.world;
    c.team = config_.team;
    c.robot = s.robot;
    c.team_size = static_cast<int>(config_.robots.size());
    c.goalkeeper = keeper;
    c.field = config_.world.field;
    c.rules = config_.world.rules;
    c.commitment = config_.timers;
    c.we_want_long_pass = config_.we_want_long_pass;
    c.pass_choice = config_.pass_choice;
    c.static_pass_receivers = config_.static_pass_receivers;
    for (const RobotSpec& o : config_.robots) c.start_positions[o.robot] = o.start;
    setup.body = BodyOf(config_.world);
    setup.world_info_period = config_.world_info_period;
    setup.manifest = s.keeper ? config_.keeper_manifest : config_.field_manifest;
    const Body& body = world_.AddRobot(s.robot, s.pose, s.start);
    auto r = std::make_unique<Robot>();
    r->number = s.robot;
    r->robot = std::make_unique<robot::Robot>(std::move(setup), body.devices,
                                              network_.Endpoint(s.robot), &clock_);
    // Placed by hand where it stands, not at its start position.
    r->robot->mutable_body()->ResetPose(s.pose, 0.01, 0.01);
    robots_.push_back(std::move(r));
    samples_[s.robot];
  }
}

ScenarioMatch::~ScenarioMatch() = default;

robot::Robot& ScenarioMatch::robot(int number) {
  for (auto& r : robots_) {
    if (r->number == number) return *r->robot;
  }
  throw std::out_of_range("scenario: no robot " + std::to_string(number));
}

void ScenarioMatch::Referee(wisdom::RefereeCommandKind kind, For target) {
  wisdom::RefereeCommand c;
  c.command = kind;
  c.target_team = target == For::kUs ? config_.team : target == For::kThem ? "magenta" : "";
  c.sequence = ++referee_sequence_;
  c.stamp = clock_.Now();
  network_.Referee(c);
}

void ScenarioMatch::TickRobot(Robot* r) {
  const wisdom::Time now = clock_.Now();
  const Body& body = world_.body(r->number);
  r->robot->mutable_body()->set_running(body.running);
  const robot::TickReport& tick = r->robot->Tick(now);
  for (const wisdom::CommitmentMessage& m : r->robot->last_messages()) sent_.push_back({now, m});

  Sample sample;
  sample.t = now;
  sample.role = tick.role;
  sample.behavior = tick.behavior;
  for (const robot::RunningAction& a : tick.actions) sample.actions.push_back(a.name);
  sample.body_action = tick.commander.substr(tick.commander.rfind(':') + 1);
  const wisdom::Commitment& c = r->robot->world().commitment();
  sample.commitment_role = c.role();
  sample.phase = c.phase();
  sample.partner = c.partner();
  sample.partners = c.partners();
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
      // Committed while one of its partners (R1 may have two) is not.
      bool one_sided = false;
      if (s.phase == wisdom::CommitmentPhase::kCommitted) {
        for (int partner : s.partners) {
          auto it = samples_.find(partner);
          // Samples of every robot are taken at the same ticks, in the same order.
          const auto committed_with_me = [&](const Sample& p) {
            return p.phase == wisdom::CommitmentPhase::kCommitted &&
                   std::find(p.partners.begin(), p.partners.end(), robot) != p.partners.end() &&
                   p.requester == s.requester && p.attempt == s.attempt;
          };
          const bool both =
              it != samples_.end() && i < it->second.size() && committed_with_me(it->second[i]);
          one_sided = one_sided || !both;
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
    for (const std::string& f : r->robot->action_failures()) {
      all.push_back("robot " + std::to_string(r->number) + ": " + f);
    }
  }
  return all;
}

std::vector<std::string> ScenarioMatch::conflicts() const {
  std::vector<std::string> all;
  for (const auto& r : robots_) {
    for (const std::string& c : r->robot->conflicts()) {
      all.push_back("robot " + std::to_string(r->number) + ": " + c);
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
