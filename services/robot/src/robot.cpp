#include "petrel/robot/robot.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>

#include "petrel/atlas/team_situation.h"
#include "petrel/cortex/hierarchy.h"
#include "petrel/cortex/hierarchy_manifest.h"
#include "petrel/cortex/level.h"
#include "petrel/robot/event_relay.h"
#include "petrel/robot/net_state_collector.h"
#include "petrel/robot/vocabulary.h"
#include "petrel/wisdom/commitment.h"
#include "petrel/wisdom/predicate_memory.h"

namespace petrel::robot {
namespace {

constexpr const char* kPartnerStoppedEvent = "PartnerStoppedCommitment";
constexpr const char* kCommandPath = "command";

// The body's view of itself, as the world model takes it (identity, role,
// behaviour and the synchronism flags are the decisions' business).
void CopyBodyState(const wisdom::WorldInfo& body, wisdom::WorldInfo* own) {
  own->pose = body.pose;
  own->pose_covariance = body.pose_covariance;
  own->velocity = body.velocity;
  own->angular_velocity = body.angular_velocity;
  own->target_pose = body.target_pose;
  own->battery_level = body.battery_level;
  own->motors_on = body.motors_on;
  own->running = body.running;
  own->kicker_operational = body.kicker_operational;
  own->has_ball = body.has_ball;
  own->ball = body.ball;
  own->obstacles = body.obstacles;
}

// The body's constants that the world model also holds come from it.
atlas::BodyConfig BodyConfigOf(const RobotSetup& s) {
  atlas::BodyConfig b = s.body;
  b.team = s.world.team;
  b.robot = s.world.robot;
  b.field = s.world.field;
  b.rules = s.world.rules;
  const auto start = s.world.start_positions.find(s.world.robot);
  b.start_pose = start != s.world.start_positions.end()
                     ? start->second
                     : wisdom::DefaultStartPosition(s.world, s.world.robot);
  b.placed_at = s.placed_at;
  return b;
}

// The engine's side of a commanded action: no net, so no events.
class CommandContext final : public cortex::ActionContext {
 public:
  std::uint64_t tick() const override { return tick_; }
  cortex::Duration now() const override { return now_; }
  std::string_view action_name() const override { return name_; }
  std::string_view net_path() const override { return kCommandPath; }
  std::optional<cortex::EventId> FindEvent(std::string_view /*name*/) const override {
    return std::nullopt;
  }
  void RaiseEvent(cortex::EventId /*event*/) override {}

  std::uint64_t tick_ = 0;
  cortex::Duration now_{0};
  std::string name_;
};

}  // namespace

class Robot::Impl {
 public:
  Impl(RobotSetup setup, const atlas::RobotDevices& devices, wisdom::TeamChannel* channel,
       const wisdom::Clock* clock)
      : channel_(channel),
        clock_(clock),
        tick_clock_(clock != nullptr ? clock->Now() : wisdom::Time{0}),
        world_(setup.world, &tick_clock_),
        body_(BodyConfigOf(setup), devices),
        world_info_period_(setup.world_info_period),
        join_wait_(setup.join_wait.value_or(setup.world.teammate_timeout)),
        joining_(!setup.manifest.empty() && setup.world.team_size > 1),
        net_state_period_(setup.net_state_period) {
    if (channel == nullptr) throw std::invalid_argument("Robot: no team channel");
    if (clock == nullptr) throw std::invalid_argument("Robot: no clock");
    RegisterVocabulary(
        VocabularyBindings{&world_, &memory_, &body_.host(), &relay_, &team_failures_},
        &vocabulary_);
    if (!setup.manifest.empty()) {
      hierarchy_ = std::make_unique<cortex::Hierarchy>(
          cortex::HierarchyLoader::LoadManifest(cortex::ReadHierarchyManifest(setup.manifest),
                                                &vocabulary_.predicates, &vocabulary_.actions));
      executor_ = std::make_unique<cortex::HierarchyExecutor>(*hierarchy_, vocabulary_.predicates,
                                                              vocabulary_.actions, setup.executor);
      if (net_state_period_.count() > 0) {
        net_states_ = std::make_unique<NetStateCollector>();
        net_state_subscription_ = executor_->Subscribe(*net_states_);
      }
    }
  }

  ~Impl() {
    if (command_.action && command_.started) command_.action->Stop(command_.context);
  }

  const TickReport& Tick(wisdom::Time now) {
    tick_clock_.Set(now);
    TickReport& r = report_;
    r.now = now;
    r.tick = ++ticks_;
    TakeInputs(&r);

    // Sense, and the team's situation in one hop from the world model.
    atlas::TeamSituation& team = body_.host().mutable_context()->team;
    atlas::FillTeammates(world_, &team.teammates);
    body_.Sense(now, team.teammates);
    CopyBodyState(body_.own(), world_.mutable_own());
    // The world stands still until the actions step: shared rankings once.
    memory_.evaluation = ticks_;
    atlas::FillTeamSituation(world_, &memory_, &team);
    if (pin_) pin_(&team);

    // Decide: the nets (or the commanded action) step every marked action;
    // a robot that has just started listens for its team first.
    r.joining = Joining(now);
    if (r.joining) {
      r.role.clear();
      r.behavior.clear();
      r.actions.clear();
    } else if (executor_) {
      Decide(now);
    } else {
      StepCommand(now);
    }
    // The referee's STOP binds in every tick: a behaviour that commands no
    // motion (sending STOPPED, say) halts the base rather than coasting.
    const bool stopped = r.joining || world_.referee().play_state() == wisdom::PlayState::kStopped;
    body_.Actuate(now, stopped ? atlas::MotionKind::kHalt : atlas::MotionKind::kStop);

    // Tell the team: now and then, and at once when what it decides on changes.
    const wisdom::WorldInfo& own = world_.own();
    // (The behaviour counts too: a recorder or a bench tells from it when a
    // robot entered or left a relational behaviour; it changes a few times a
    // second at most.)
    const bool news = ticks_ == 1 || world_.OwnSyncFlags().bits() != published_.sync.bits() ||
                      own.role != published_.role || own.behavior != published_.behavior ||
                      own.running != published_.running || own.has_ball != published_.has_ball ||
                      own.pass_outlook != published_.pass_outlook;
    if (news || now - published_at_ >= world_info_period_) {
      published_ = world_.NextWorldInfo();
      channel_->Publish(published_);
      published_at_ = now;
      ++record_.world_infos_sent;
    }
    PublishNetState(now);
    outgoing_ = world_.TakeOutgoingCommitmentMessages();
    for (const wisdom::CommitmentMessage& m : outgoing_) channel_->Publish(m);
    r.messages_sent = static_cast<int>(outgoing_.size());
    r.commander = body_.host().commander();
    r.commander_status = body_.host().commander_status();
    Record(r);
    return r;
  }

  // The nets' state after a change, at most every net_state_period_.
  void PublishNetState(wisdom::Time now) {
    if (!net_states_ || !net_states_->changed()) return;
    if (net_state_at_ && now - *net_state_at_ < net_state_period_) return;
    net_state_.team = world_.config().team;
    net_state_.robot = world_.robot();
    ++net_state_.sequence_number;
    net_state_.stamp = now;
    net_state_.tick = ticks_;
    net_states_->Fill(&net_state_);
    channel_->Publish(net_state_);
    net_state_at_ = now;
    ++record_.net_states_sent;
  }

  // Whether the robot still listens for its team (RobotSetup::join_wait):
  // from its first tick until every teammate was heard or the wait is over.
  bool Joining(wisdom::Time now) {
    if (!joining_) return false;
    if (!first_tick_) first_tick_ = now;
    int heard = 0;
    for (const auto& [number, record] : world_.teammates()) heard += world_.IsFresh(record) ? 1 : 0;
    if (heard + 1 >= world_.config().team_size || now - *first_tick_ >= join_wait_) {
      joining_ = false;
    }
    return joining_;
  }

  void TakeInputs(TickReport* r) {
    infos_.clear();
    channel_->TakeWorldInfo(&infos_);
    for (const wisdom::WorldInfo& w : infos_) {
      world_.OnWorldInfo(w);
      if (w.team == world_.config().team && w.robot != world_.robot()) {
        record_.teammates_heard.insert(w.robot);
      }
    }
    commands_.clear();
    r->referee_commands = static_cast<int>(channel_->TakeRefereeCommands(&commands_));
    for (const wisdom::RefereeCommand& c : commands_) world_.OnRefereeCommand(c);
    messages_.clear();
    r->commitment_messages = static_cast<int>(channel_->TakeCommitments(&messages_));
    for (const wisdom::CommitmentMessage& m : messages_) world_.OnCommitmentMessage(m);
  }

  void Decide(wisdom::Time now) {
    const wisdom::Commitment& c = world_.commitment();
    const bool partner_stopped = c.active() && c.partner_stopped();
    if (partner_stopped && !partner_stopped_before_) executor_->RaiseEvent(kPartnerStoppedEvent);
    partner_stopped_before_ = partner_stopped;

    executor_->Tick(now);
    for (const std::string& event : relay_.Take()) executor_->RaiseEvent(event);

    executor_->CollectRunningActions(&refs_);
    std::vector<RunningAction>& actions = report_.actions;
    actions.resize(refs_.size());
    for (std::size_t i = 0; i < refs_.size(); ++i) {
      actions[i].net_path.assign(refs_[i].net_path);
      actions[i].name.assign(refs_[i].name);
    }
    FindRoleAndBehavior(&report_.role, &report_.behavior);
    world_.mutable_own()->role = report_.role;
    world_.mutable_own()->behavior = report_.behavior;
    NotePassChoice(now);
  }

  // A dynamic pass asked for in this tick after the nets chose it
  // (ShortPassMoreLikely evaluated in the same tick): its outlook goes into
  // the record and, with the next WorldInfo, to the bus and the recording.
  void NotePassChoice(wisdom::Time now) {
    const wisdom::Commitment& c = world_.commitment();
    if (c.role() != wisdom::CommitmentRole::kRequester || !wisdom::IsDynamicPass(c.behavior()) ||
        c.attempt_start() == last_request_) {
      return;
    }
    last_request_ = c.attempt_start();
    wisdom::PassOutlook outlook = memory_.pass_outlook;
    if (!outlook.valid || outlook.at != now) return;  // not chosen: a Supporter's long pass
    outlook.choice = c.behavior();                    // what was asked for
    world_.mutable_own()->pass_outlook = outlook;
    record_.pass_choices.push_back(outlook);
  }

  void StepCommand(wisdom::Time now) {
    report_.role.clear();
    report_.behavior.clear();
    report_.actions.clear();
    Commanded& c = command_;
    c.context.tick_ = ticks_;
    c.context.now_ = now;
    if (c.pending) {
      if (c.action && c.started) c.action->Stop(c.context);
      c.action = std::move(c.pending);
      c.context.name_ = c.pending_name;
      c.started = false;
    }
    if (!c.action) return;
    if (!c.started) {
      c.action->Start(c.context);
      c.started = true;
    }
    c.action->Step(c.context);
    relay_.Take();  // a commanded team action's event has no net to go to
    report_.actions.push_back(RunningAction{kCommandPath, c.context.name_});
  }

  void FindRoleAndBehavior(std::string* role, std::string* behavior) const {
    const std::vector<int> running = executor_->RunningNodes();
    int role_node = -1;
    role->clear();
    for (int n : running) {
      if (hierarchy_->node(n).parent == 0) {
        role_node = n;
        *role = hierarchy_->node(n).net_name;
        break;
      }
    }
    const std::string* any = nullptr;
    for (int n : running) {
      const cortex::Hierarchy::Node& node = hierarchy_->node(n);
      if (node.level != cortex::Level::kBehaviorExecutor) continue;
      if (node.parent == role_node) {
        *behavior = node.net_name;
        return;
      }
      if (any == nullptr) any = &node.net_name;
    }
    if (any != nullptr) {
      *behavior = *any;
    } else {
      behavior->clear();
    }
  }

  void Record(const TickReport& r) {
    RobotRecord& rec = record_;
    const double dt = rec.ticks > 0 ? wisdom::ToSeconds(r.now - last_now_) : 0.0;
    last_now_ = r.now;
    ++rec.ticks;
    rec.referee_commands += r.referee_commands;
    if (!r.role.empty()) rec.role_s[r.role] += dt;
    if (!r.behavior.empty()) rec.behavior_s[r.behavior] += dt;
    for (const RunningAction& a : r.actions) {
      if (rec.actions.count(a.name) == 0) rec.actions.insert(a.name);
    }
    if (r.commander != last_commander_) {
      if (!r.commander.empty()) {
        ++rec.body_actions[r.commander.substr(r.commander.rfind(':') + 1)];
      }
      last_commander_ = r.commander;
    }
    rec.has_ball_s += published_.has_ball ? dt : 0.0;
    const bool committed = world_.commitment().committed();
    rec.commitments += committed && !was_committed_;
    // A receiver's pass: open from its commitment until kPassReceiveGrace after
    // it; counted at the ball's arrival (the ball held at the start does not count).
    const bool receiver =
        committed && world_.commitment().role() == wisdom::CommitmentRole::kAccepter;
    if (receiver && !was_committed_) {
      receive_open_ = !published_.has_ball;
      receive_until_.reset();
    }
    if (receive_open_ && !committed && was_committed_) {
      receive_until_ = r.now + wisdom::Seconds(kPassReceiveGrace);
    }
    if (receive_open_ && receive_until_ && r.now > *receive_until_) receive_open_ = false;
    if (receive_open_ && published_.has_ball) {
      ++rec.passes_received;
      receive_open_ = false;
    }
    was_committed_ = committed;
  }

  struct Commanded {
    std::unique_ptr<cortex::PrimitiveAction> action;
    std::unique_ptr<cortex::PrimitiveAction> pending;
    std::string pending_name;
    bool started = false;
    CommandContext context;
  };

  wisdom::TeamChannel* channel_;
  const wisdom::Clock* clock_;
  // The world model sees the tick's instant until the next tick, so a
  // predicate and the action it enables agree (no request expires between).
  wisdom::ManualClock tick_clock_;
  wisdom::WorldModel world_;
  wisdom::PredicateMemory memory_;
  wisdom::Time last_request_{-1};  // attempt_start() of the last request noted
  atlas::Body body_;
  EventRelay relay_;
  std::vector<std::string> team_failures_;
  Vocabulary vocabulary_;
  std::unique_ptr<cortex::Hierarchy> hierarchy_;
  std::unique_ptr<cortex::HierarchyExecutor> executor_;
  Commanded command_;
  std::function<void(atlas::TeamSituation*)> pin_;
  bool partner_stopped_before_ = false;

  std::uint64_t ticks_ = 0;
  TickReport report_;
  RobotRecord record_;
  wisdom::Time last_now_{0};
  std::string last_commander_;
  bool was_committed_ = false;
  bool receive_open_ = false;                  // a receiver's pass may still arrive
  std::optional<wisdom::Time> receive_until_;  // ... until then (unset: still committed)
  wisdom::WorldInfo published_;
  wisdom::Duration world_info_period_;
  wisdom::Time published_at_{0};
  const wisdom::Duration join_wait_;
  bool joining_;
  std::optional<wisdom::Time> first_tick_;
  const wisdom::Duration net_state_period_;
  // Null when the robot runs no nets or sends no NetState.
  std::unique_ptr<NetStateCollector> net_states_;
  cortex::Subscription net_state_subscription_;
  wisdom::NetStateMessage net_state_;
  std::optional<wisdom::Time> net_state_at_;

  // Reused every tick.
  std::vector<wisdom::WorldInfo> infos_;
  std::vector<wisdom::RefereeCommand> commands_;
  std::vector<wisdom::CommitmentMessage> messages_;
  std::vector<wisdom::CommitmentMessage> outgoing_;
  std::vector<cortex::HierarchyExecutor::ActionRef> refs_;
};

Robot::Robot(RobotSetup setup, const atlas::RobotDevices& devices, wisdom::TeamChannel* channel,
             const wisdom::Clock* clock)
    : impl_(std::make_unique<Impl>(std::move(setup), devices, channel, clock)) {}

Robot::~Robot() = default;

const TickReport& Robot::Tick(wisdom::Time now) {
  return impl_->Tick(now);
}

void Robot::Command(const std::string& name,
                    const std::vector<std::pair<std::string, cortex::ArgValue>>& args) {
  if (impl_->executor_) throw std::logic_error("Robot::Command: this robot's nets decide");
  impl_->command_.pending = impl_->vocabulary_.actions.Create(name, args);
  impl_->command_.pending_name = name;
  // Running until the new action has stepped.
  impl_->report_.commander_status = atlas::ActionStatus::kRunning;
}

void Robot::ClearCommand() {
  Impl::Commanded& c = impl_->command_;
  c.pending.reset();
  if (c.action && c.started) c.action->Stop(c.context);
  c.action.reset();
  c.started = false;
}

void Robot::PinTeamSituation(std::function<void(atlas::TeamSituation*)> pin) {
  if (impl_->executor_) {
    throw std::logic_error("Robot::PinTeamSituation: this robot's nets decide");
  }
  impl_->pin_ = std::move(pin);
}

const wisdom::Clock& Robot::clock() const {
  return *impl_->clock_;
}
const wisdom::WorldModel& Robot::world() const {
  return impl_->world_;
}
wisdom::WorldModel* Robot::mutable_world() {
  return &impl_->world_;
}
const atlas::Body& Robot::body() const {
  return impl_->body_;
}
atlas::Body* Robot::mutable_body() {
  return &impl_->body_;
}
const cortex::HierarchyExecutor* Robot::executor() const {
  return impl_->executor_.get();
}

cortex::Subscription Robot::Subscribe(cortex::NetObserver& observer) {
  if (!impl_->executor_) throw std::logic_error("Robot::Subscribe: this robot runs no nets");
  return impl_->executor_->Subscribe(observer);
}

const TickReport& Robot::last_tick() const {
  return impl_->report_;
}
const wisdom::WorldInfo& Robot::last_published() const {
  return impl_->published_;
}
const std::vector<wisdom::CommitmentMessage>& Robot::last_messages() const {
  return impl_->outgoing_;
}

const RobotRecord& Robot::record() const {
  return impl_->record_;
}

const std::vector<std::string>& Robot::action_failures() const {
  return impl_->team_failures_;
}

const std::vector<std::string>& Robot::body_failures() const {
  return impl_->body_.host().failures();
}

const std::vector<std::string>& Robot::conflicts() const {
  return impl_->body_.host().conflicts();
}

bool Robot::game_over() const {
  return impl_->world_.referee().phase() == wisdom::MatchPhase::kGameOver;
}

}  // namespace petrel::robot
