#pragma once
/// @file
/// The one hop from the world model to what the primitive actions read of the
/// team: TeamSituationOf() fills ActionContext::team from wisdom's state.

#include "petrel/atlas/action_context.h"
#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::atlas {

/// The fresh teammates' latest WorldInfo into @p out, in robot-number order
/// (TeamSituation::teammates; the body senses with them before the rest of the
/// situation is known). Reuses @p out's storage.
void FillTeammates(const wisdom::WorldModel& world, std::vector<wisdom::WorldInfo>* out);

/// Writes into @p out everything else @p world says now: the role net running
/// (its published role), whether it is the goalkeeper, the set piece and whose
/// it is, the partner of the commitment attempt, the dynamic pass announced,
/// the thresholds and the postures (wisdom::PosturesOf) of the robot's own
/// state as it is now. `teammates` is FillTeammates()'s.
/// @param[in,out] memory the predicates' memory (the fixed roles).
void FillTeamSituation(const wisdom::WorldModel& world, wisdom::PredicateMemory* memory,
                       TeamSituation* out);

}  // namespace petrel::atlas
