#pragma once
/// @file
/// The team's primitive actions: the commitment protocol (thesis 2.5.1-2.5.3,
/// 3.4.2) over wisdom::Commitment and the synchronism actions (2.5.4, 3.4)
/// over wisdom::WorldModel::RaiseSyncFlag(). Each does its work once per run
/// (the first Step() after Start()) and then raises its event, in the net that
/// runs it and through the EventRelay, so the `event.` transitions that wait
/// for it fire in the next tick (docs/nets.md, "Events").
///
/// | action | wisdom | event |
/// |---|---|---|
/// | SendStaticPassRequest | Commitment::SendRequest(kStaticPass) | StaticPassRequestSent |
/// | SendShortPassRequest | SendRequest(kShortPass) | ShortPassRequestSent |
/// | SendLongPassRequest | SendRequest(kLongPass) | LongPassRequestSent |
/// | SendStaticPassAccept | SendAccept({kStaticPass}) | StaticPassAcceptSent |
/// | SendDynamicPassAccept | SendAccept({kShortPass, kLongPass}) | DynamicPassAcceptSent |
/// | SendConfirm | SendConfirm(ChoosePartners(static_pass_receivers)) | ConfirmSent |
/// | PassToFallbackReceiver | ChooseTarget(fallback()) | FallbackReceiverChosen |
/// | SendCommitted | SendCommitted(now, ChoosePartner()) | CommittedSent |
/// | SendStopped | SendStopped() | StoppedSent |
/// | AbandonCommitment | Abandon() | CommitmentAbandoned |
/// | SendDoingPass | RaiseSyncFlag(kDoingShortPass or kDoingLongPass) | DoingPassSent |
/// | SendReady2Receive, SendFoulTaken, SendPassDone, SendDynamicPassEnded, SendPenaltyTaken |
/// RaiseSyncFlag(that flag) | Ready2ReceiveSent, FoulTakenSent, ... |

#include <string>
#include <vector>

#include "petrel/cortex/action_registry.h"
#include "petrel/robot/event_relay.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::robot {

/// What the team actions act on. Both outlive the actions.
struct TeamActionEnvironment {
  wisdom::WorldModel* world = nullptr;  ///< not null
  EventRelay* relay = nullptr;          ///< nullable: events go to the running net only
  /// Where an action that could not do its work says why (e.g. SendAccept with
  /// no pending request). Nullable. An action that fails raises no event.
  std::vector<std::string>* failures = nullptr;
};

/// Registers every team action in @p registry.
/// @pre env.world != nullptr. @throws std::invalid_argument on a duplicate name.
void RegisterTeamActions(const TeamActionEnvironment& env, cortex::ActionRegistry* registry);

/// The names RegisterTeamActions() registers, in its order.
const std::vector<std::string>& TeamActionNames();

/// "The most adequate partner" (2.5.1 step 4) among the acceptors of R1's
/// request: the one whose fresh WorldInfo puts it nearest the team's ball; the
/// first acceptor when nobody knows the ball or no acceptor is fresh; -1 without
/// acceptors.
int ChoosePartner(const wisdom::WorldModel& world);
/// Up to @p count acceptors of R1's request, the most adequate first: nearest
/// the team's ball by their fresh WorldInfo, then those without one in order of
/// arrival (in order of arrival when nobody knows the ball). The first is
/// ChoosePartner(); SendConfirm confirms static_pass_receivers of them.
std::vector<int> ChoosePartners(const wisdom::WorldModel& world, int count);

}  // namespace petrel::robot
