#pragma once
/// @file
/// Predicates of the commitment protocol (thesis 2.5.1-2.5.3, 3.4.1, 3.4.2):
/// what was received in the current attempt, the protocol timers, and the
/// commitment managers (Committed<Partner>, NotCommitted<Partner>,
/// EndCommitment<Me>, <Partner>StoppedCommitment).

#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::wisdom::predicates {

/// Idle, and a teammate's request (any behaviour) is pending.
bool RequestReceived(const WorldModel& world, PredicateMemory* memory);
/// Idle, and a teammate's static-pass request is pending.
bool StaticPassRequest(const WorldModel& world, PredicateMemory* memory);
/// R1, still choosing, and at least one ACCEPT arrived (step 3).
bool AcceptReceived(const WorldModel& world, PredicateMemory* memory);
/// R1 of a dynamic pass: ACCEPTs arrived and dynamic_pass_accept_window has
/// passed since the first, so every teammate that answered the same REQUEST
/// can be compared (3.4.2, with the partner chosen as in the static pass).
/// Other behaviours: AcceptReceived.
bool AcceptsCollected(const WorldModel& world, PredicateMemory* memory);
/// R2 received CONFIRM (step 5).
bool ConfirmReceived(const WorldModel& world, PredicateMemory* memory);
/// R2 received REJECT (step 5).
bool RejectReceived(const WorldModel& world, PredicateMemory* memory);
/// The partner's COMMITTED arrived in this attempt (steps 6, 7).
bool CommittedReceived(const WorldModel& world, PredicateMemory* memory);
/// Step 3: R1's wait for accepts is over. Static pass: static_pass_request_wait,
/// or at once when OnlyRobotRunning or GameIsStarted (3.4.1). Dynamic pass:
/// never (no timer, 3.4.2). Otherwise request_wait.
bool RequestTimeExpired(const WorldModel& world, PredicateMemory* memory);
/// Step 5: R2 got neither CONFIRM/COMMITTED nor REJECT within confirm_wait.
bool ConfirmTimeExpired(const WorldModel& world, PredicateMemory* memory);
/// Steps 6, 7: the partner's COMMITTED did not come within committed_wait.
bool CommittedTimeExpired(const WorldModel& world, PredicateMemory* memory);
/// Committed<Partner>: both robots committed and nobody stopped (2.5.2).
bool CommittedPartner(const WorldModel& world, PredicateMemory* memory);
/// NotCommitted<Partner>: the partner left the attempt (STOPPED, a new
/// request), or, once committed, its WorldInfo is stale, it stopped running,
/// or it shows Committed lowered later than committed_wait after we committed.
bool NotCommittedPartner(const WorldModel& world, PredicateMemory* memory);
/// EndCommitment<Me>: committed, and the relational behaviour is over for
/// this robot: static pass, OurFoulTaken or StopFoulCommitment; dynamic pass,
/// DynamicPassEnded or StopDynamicPass.
bool EndCommitmentMe(const WorldModel& world, PredicateMemory* memory);
/// <Partner>StoppedCommitment: the partner sent STOPPED in this attempt (2.5.3).
bool PartnerStoppedCommitment(const WorldModel& world, PredicateMemory* memory);

}  // namespace petrel::wisdom::predicates
