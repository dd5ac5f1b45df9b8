#include "petrel/robot/team_actions.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "petrel/wisdom/geometry.h"

namespace petrel::robot {
namespace {

using wisdom::Commitment;
using wisdom::CommitmentRole;
using wisdom::RelationalBehavior;
using wisdom::SyncFlag;
using wisdom::WorldModel;

/// Does the work; returns an empty string on success, else why it could not.
using Work = std::function<std::string(WorldModel* world)>;

struct TeamActionSpec {
  const char* name;
  const char* event;  ///< raised when the work is done
  const char* doc;
  Work work;
  /// Raised instead when the work could not be done (nullptr: it cannot
  /// fail); the net running the action must leave on it (the generator of the
  /// team's nets checks every such place has that exit).
  const char* failure_event = nullptr;
};

class TeamAction final : public cortex::PrimitiveAction {
 public:
  TeamAction(const TeamActionSpec& spec, const TeamActionEnvironment& env)
      : spec_(spec), env_(env) {}

  void Start(cortex::ActionContext& context) override {
    done_ = false;
    event_ = context.FindEvent(spec_.event);
    failure_event_ =
        spec_.failure_event != nullptr ? context.FindEvent(spec_.failure_event) : std::nullopt;
  }

  void Step(cortex::ActionContext& context) override {
    if (done_) return;
    done_ = true;
    const std::string failure = spec_.work(env_.world);
    if (!failure.empty()) {
      if (env_.failures != nullptr) {
        env_.failures->push_back(std::string(context.net_path()) + ":" + spec_.name + ": " +
                                 failure);
      }
      if (spec_.failure_event != nullptr) Raise(context, failure_event_, spec_.failure_event);
      return;
    }
    Raise(context, event_, spec_.event);
  }

  void Stop(cortex::ActionContext& /*context*/) override {}

 private:
  // In the behaviour net that runs the action, and one level up (EventRelay).
  void Raise(cortex::ActionContext& context, const std::optional<cortex::EventId>& id,
             const char* name) {
    if (id) context.RaiseEvent(*id);
    if (env_.relay != nullptr) env_.relay->Raise(name);
  }

  const TeamActionSpec& spec_;
  TeamActionEnvironment env_;
  bool done_ = false;
  std::optional<cortex::EventId> event_;
  std::optional<cortex::EventId> failure_event_;
};

Work Request(RelationalBehavior behavior) {
  return [behavior](WorldModel* w) {
    w->mutable_commitment()->SendRequest(behavior, w->now());
    return std::string();
  };
}

Work Accept(std::vector<RelationalBehavior> behaviors) {
  return [behaviors](WorldModel* w) {
    if (!w->commitment().NewestPendingRequest(w->now(), behaviors)) {
      return std::string("no pending request to accept");
    }
    w->mutable_commitment()->SendAccept(w->now(), behaviors);
    return std::string();
  };
}

Work Flag(SyncFlag flag) {
  return [flag](WorldModel* w) {
    w->RaiseSyncFlag(flag);
    return std::string();
  };
}

const std::vector<TeamActionSpec>& Specs() {
  static const std::vector<TeamActionSpec> kSpecs = {
      {"SendStaticPassRequest", "StaticPassRequestSent",
       "2.5.1 step 1: broadcasts REQUEST for a static pass",
       Request(RelationalBehavior::kStaticPass)},
      {"SendShortPassRequest", "ShortPassRequestSent",
       "3.4.2, table 16: broadcasts REQUEST for a short pass",
       Request(RelationalBehavior::kShortPass)},
      {"SendLongPassRequest", "LongPassRequestSent",
       "3.4.2, table 17: broadcasts REQUEST for a long pass",
       Request(RelationalBehavior::kLongPass)},
      {"SendStaticPassAccept", "StaticPassAcceptSent",
       "2.5.1 step 2: answers the newest static-pass request with ACCEPT",
       Accept({RelationalBehavior::kStaticPass}), "StaticPassAcceptFailed"},
      {"SendDynamicPassAccept", "DynamicPassAcceptSent",
       "3.4.2: answers the newest dynamic-pass request with ACCEPT",
       Accept({RelationalBehavior::kShortPass, RelationalBehavior::kLongPass}),
       "DynamicPassAcceptFailed"},
      {"SendConfirm", "ConfirmSent",
       "2.5.1 step 4: CONFIRM to the chosen acceptor, REJECT to the others",
       [](WorldModel* w) {
         const Commitment& c = w->commitment();
         if (c.role() != CommitmentRole::kRequester || c.partner() >= 0) {
           return std::string("not a requester choosing its partner");
         }
         const std::vector<int> partners =
             ChoosePartners(*w, std::max(1, w->config().static_pass_receivers));
         if (partners.empty()) return std::string("no acceptor to confirm");
         w->mutable_commitment()->SendConfirm(partners, w->now());
         return std::string();
       },
       "ConfirmFailed"},
      {"PassToFallbackReceiver", "FallbackReceiverChosen",
       "a static pass of three robots: the pass goes to the second receiver "
       "(Commitment::ChooseTarget(fallback()); nothing is sent)",
       [](WorldModel* w) {
         const int fallback = w->commitment().fallback();
         if (fallback < 0) return std::string("no second receiver");
         w->mutable_commitment()->ChooseTarget(fallback);
         return std::string();
       },
       "FallbackReceiverFailed"},
      {"SendCommitted", "CommittedSent",
       "2.5.1 steps 5-6 (3.4.2 step 4 for R1: chooses the partner, REJECT to the others): "
       "COMMITTED to the partner",
       [](WorldModel* w) {
         const Commitment& c = w->commitment();
         if (!c.active()) return std::string("no attempt in progress");
         int partner = c.partner();
         if (c.role() == CommitmentRole::kRequester && partner < 0) {
           partner = ChoosePartner(*w);
           if (partner < 0) return std::string("no acceptor to commit to");
         }
         w->mutable_commitment()->SendCommitted(w->now(), partner);
         return std::string();
       },
       "CommittedFailed"},
      {"SendStopped", "StoppedSent",
       "2.5.2-2.5.3 EndCommitment<Me>: STOPPED to the partner (broadcast without one); "
       "ends the attempt (no-op when idle)",
       [](WorldModel* w) {
         w->mutable_commitment()->SendStopped(w->now());
         return std::string();
       }},
      {"AbandonCommitment", "CommitmentAbandoned",
       "2.5.1: ends the attempt without a message (the partner already knows)",
       [](WorldModel* w) {
         w->mutable_commitment()->Abandon(w->now());
         return std::string();
       }},
      {"SendDoingPass", "DoingPassSent",
       "3.4.2: announces the dynamic pass of the attempt (raises DoingShortPass or DoingLongPass)",
       [](WorldModel* w) {
         const Commitment& c = w->commitment();
         if (!c.active()) return std::string("no attempt in progress");
         switch (c.behavior()) {
           case RelationalBehavior::kShortPass: w->RaiseSyncFlag(SyncFlag::kDoingShortPass); break;
           case RelationalBehavior::kLongPass: w->RaiseSyncFlag(SyncFlag::kDoingLongPass); break;
           default: return std::string("the attempt is not a dynamic pass");
         }
         return std::string();
       },
       "DoingPassFailed"},
      {"SendReady2Receive", "Ready2ReceiveSent",
       "3.4.1-3.4.2: raises Ready2Receive (Ready2ReceiveFoul, PartnerReady2Receive)",
       Flag(SyncFlag::kReady2Receive)},
      {"SendFoulTaken", "FoulTakenSent", "3.4.1: raises FoulTaken (OurFoulTaken)",
       Flag(SyncFlag::kFoulTaken)},
      {"SendPassDone", "PassDoneSent", "3.4.2: raises PassDone (PassDone)",
       Flag(SyncFlag::kPassDone)},
      {"SendDynamicPassEnded", "DynamicPassEndedSent",
       "3.4.2: raises DynamicPassEnded (DynamicPassEnded)", Flag(SyncFlag::kDynamicPassEnded)},
      {"SendPenaltyTaken", "PenaltyTakenSent", "3.3: raises PenaltyTaken (PenaltyTaken)",
       Flag(SyncFlag::kPenaltyTaken)},
  };
  return kSpecs;
}

}  // namespace

void RegisterTeamActions(const TeamActionEnvironment& env, cortex::ActionRegistry* registry) {
  if (env.world == nullptr) throw std::invalid_argument("RegisterTeamActions: no world model");
  for (const TeamActionSpec& spec : Specs()) {
    std::vector<std::string> events = {spec.event};
    if (spec.failure_event != nullptr) events.emplace_back(spec.failure_event);
    registry->Register(cortex::ActionManifest{spec.name, spec.doc, events, {}},
                       [&spec, env] { return std::make_unique<TeamAction>(spec, env); });
  }
}

const std::vector<std::string>& TeamActionNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> out;
    for (const TeamActionSpec& spec : Specs()) out.emplace_back(spec.name);
    return out;
  }();
  return kNames;
}

std::vector<int> ChoosePartners(const WorldModel& world, int count) {
  std::vector<int> order = world.commitment().acceptors();
  const auto ball = world.BallOfTeam();
  if (ball) {
    // Nearest the ball first; acceptors without a fresh WorldInfo after the
    // others, in order of arrival.
    auto distance = [&](int robot) {
      const wisdom::TeammateRecord* record = world.FreshTeammate(robot);
      return record == nullptr ? std::numeric_limits<double>::infinity()
                               : wisdom::Distance(record->info.pose.position(), ball->position);
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return distance(a) < distance(b); });
  }
  if (static_cast<int>(order.size()) > count) order.resize(static_cast<std::size_t>(count));
  return order;
}

int ChoosePartner(const WorldModel& world) {
  const std::vector<int> partners = ChoosePartners(world, 1);
  return partners.empty() ? -1 : partners.front();
}

}  // namespace petrel::robot
