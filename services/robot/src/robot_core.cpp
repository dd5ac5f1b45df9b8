#include "petrel/robot/robot_core.h"

#include <algorithm>
#include <set>
#include <utility>

#include "petrel/cortex/hierarchy.h"
#include "petrel/cortex/hierarchy_manifest.h"
#include "petrel/cortex/level.h"
#include "petrel/robot/event_relay.h"
#include "petrel/robot/external_action.h"
#include "petrel/robot/robot_predicates.h"
#include "petrel/robot/team_actions.h"
#include "petrel/wisdom/positions.h"
#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/predicates_pass.h"
#include "petrel/wisdom/roles.h"

namespace petrel::robot {
namespace {

constexpr const char* kPartnerStoppedEvent = "PartnerStoppedCommitment";

cortex::Hierarchy Load(const std::string& manifest, const cortex::PredicateRegistry* predicates,
                       const cortex::ActionRegistry* actions) {
  return cortex::HierarchyLoader::LoadManifest(cortex::ReadHierarchyManifest(manifest), predicates,
                                               actions);
}

}  // namespace

class RobotCore::Impl {
 public:
  Impl(RobotCoreConfig config, const wisdom::Clock* clock)
      : source_(clock),
        tick_clock_(clock->Now()),
        world_(std::move(config.world), &tick_clock_),
        external_(config.external_actions.begin(), config.external_actions.end()) {
    RegisterWisdomPredicates(world_, &memory_, &predicates_);
    RegisterTeamActions(TeamActionEnvironment{&world_, &relay_, &failures_}, &actions_);
    RegisterExternalActions(config.external_actions, &actions_);
    for (const std::string& name : TeamActionNames()) external_.erase(name);
    hierarchy_ =
        std::make_unique<cortex::Hierarchy>(Load(config.manifest, &predicates_, &actions_));
    executor_ = std::make_unique<cortex::HierarchyExecutor>(*hierarchy_, predicates_, actions_,
                                                            config.executor);
  }

  void Latch() { tick_clock_.Set(source_->Now()); }

  RobotTick Tick() {
    Latch();
    const wisdom::Commitment& c = world_.commitment();
    const bool partner_stopped = c.active() && c.partner_stopped();
    if (partner_stopped && !partner_stopped_before_) executor_->RaiseEvent(kPartnerStoppedEvent);
    partner_stopped_before_ = partner_stopped;

    executor_->Tick(world_.now());
    for (const std::string& event : relay_.Take()) executor_->RaiseEvent(event);

    RobotTick out;
    for (const std::string& running : executor_->RunningActions()) {
      const std::size_t colon = running.rfind(':');
      MarkedAction a{running.substr(0, colon), running.substr(colon + 1)};
      if (external_.count(a.name) != 0) out.external.push_back(a.name);
      out.actions.push_back(std::move(a));
    }
    FindRoleAndBehavior(&out.role, &out.behavior);
    world_.mutable_own()->role = out.role;
    world_.mutable_own()->behavior = out.behavior;
    out.world_info = world_.NextWorldInfo();
    out.messages = world_.TakeOutgoingCommitmentMessages();
    out.directives = Directives();
    return out;
  }

  BodyDirectives Directives() {
    BodyDirectives d;
    d.dribble = wisdom::DribblePosition(world_);
    d.take_foul = wisdom::TakeFoulPosition(world_);
    d.receive_foul = wisdom::ReceiveFoulPosition(world_);
    const int rank = wisdom::FixedRoles(world_, &memory_).goal_rank;
    d.defender = wisdom::DefenderPosition(world_, rank < 0 ? 0 : rank);
    d.dynamic_pass_receive = wisdom::DynamicPassReceivePosition(world_);
    const wisdom::Commitment& c = world_.commitment();
    d.partner = c.active() ? c.partner() : -1;
    d.short_pass = wisdom::predicates::DoingShortPass(world_, &memory_);
    d.long_pass = wisdom::predicates::DoingLongPass(world_, &memory_);
    return d;
  }

  void FindRoleAndBehavior(std::string* role, std::string* behavior) const {
    const std::vector<int> running = executor_->RunningNodes();
    int role_node = -1;
    for (int n : running) {
      if (hierarchy_->node(n).parent == 0) {
        role_node = n;
        *role = hierarchy_->node(n).net_name;
        break;
      }
    }
    std::string any;
    for (int n : running) {
      const cortex::Hierarchy::Node& node = hierarchy_->node(n);
      if (node.level != cortex::Level::kBehaviorExecutor) continue;
      if (node.parent == role_node) {
        *behavior = node.net_name;
        return;
      }
      if (any.empty()) any = node.net_name;
    }
    *behavior = any;
  }

  const wisdom::Clock* source_;
  wisdom::ManualClock tick_clock_;
  wisdom::WorldModel world_;
  wisdom::PredicateMemory memory_;
  cortex::PredicateRegistry predicates_;
  cortex::ActionRegistry actions_;
  EventRelay relay_;
  std::vector<std::string> failures_;
  std::set<std::string> external_;
  std::unique_ptr<cortex::Hierarchy> hierarchy_;
  std::unique_ptr<cortex::HierarchyExecutor> executor_;
  bool partner_stopped_before_ = false;
};

RobotCore::RobotCore(RobotCoreConfig config, const wisdom::Clock* clock)
    : impl_(std::make_unique<Impl>(std::move(config), clock)) {}

RobotCore::~RobotCore() = default;

void RobotCore::OnWorldInfo(const wisdom::WorldInfo& info) {
  impl_->Latch();
  impl_->world_.OnWorldInfo(info);
}

void RobotCore::OnRefereeCommand(const wisdom::RefereeCommand& command) {
  impl_->Latch();
  impl_->world_.OnRefereeCommand(command);
}

void RobotCore::OnCommitmentMessage(const wisdom::CommitmentMessage& message) {
  impl_->Latch();
  impl_->world_.OnCommitmentMessage(message);
}

wisdom::WorldInfo* RobotCore::mutable_own() {
  return impl_->world_.mutable_own();
}

RobotTick RobotCore::Tick() {
  return impl_->Tick();
}

const wisdom::WorldModel& RobotCore::world() const {
  return impl_->world_;
}

const cortex::HierarchyExecutor& RobotCore::executor() const {
  return *impl_->executor_;
}

cortex::Subscription RobotCore::Subscribe(cortex::NetObserver& observer) {
  return impl_->executor_->Subscribe(observer);
}

const std::vector<std::string>& RobotCore::action_failures() const {
  return impl_->failures_;
}

std::vector<std::string> RobotCore::ExternalActionsOf(const std::string& manifest) {
  const cortex::Hierarchy h = Load(manifest, nullptr, nullptr);
  std::vector<std::string> out;
  const std::vector<std::string>& team = TeamActionNames();
  for (const std::string& a : h.actions()) {
    if (std::find(team.begin(), team.end(), a) == team.end()) out.push_back(a);
  }
  return out;
}

}  // namespace petrel::robot
