#pragma once
/// @file
/// Predicates of the TeamOrganizer (thesis 3.2.1, TacticBase). Every predicate
/// of Petrel has the signature `bool P(const WorldModel&, PredicateMemory*)`
/// (predicate_table.h lists them by name). @pre memory != nullptr.

#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::wisdom::predicates {

/// Motors on and the robot plays (not stopped by a human); NOT_IsRunning makes
/// the tactic stop the robot (its Stop and SendStopped actions).
bool IsRunning(const WorldModel& world, PredicateMemory* memory);
/// This robot is the team's goalkeeper (configured, or so its state says).
bool IsGoalkeeper(const WorldModel& world, PredicateMemory* memory);
/// This robot sees the ball and is the field robot closest to it (goalkeeper,
/// stale and stopped teammates excluded), with the ranking margin. Live: not fixed.
bool ClosestToBall(const WorldModel& world, PredicateMemory* memory);
/// Second in the same ranking (a robot that knows the ball only from a
/// teammate may be second, never first). Live.
bool SecondClosestToBall(const WorldModel& world, PredicateMemory* memory);
/// Among the num_defenders field robots closest to our goal (with margin). Live.
bool AmIDefender(const WorldModel& world, PredicateMemory* memory);
/// Role Attacker: ClosestToBall and not the goalkeeper; fixed during set
/// pieces and passes (FixedRoles()).
bool ShouldIGo(const WorldModel& world, PredicateMemory* memory);
/// Role Defender: AmIDefender, neither ClosestToBall nor SecondClosestToBall,
/// not the goalkeeper; fixed during set pieces and the robot's commitments.
bool ShouldIDefend(const WorldModel& world, PredicateMemory* memory);
/// Role Supporter: SecondClosestToBall, or neither Attacker nor Defender; not
/// the goalkeeper; fixed like ShouldIGo.
bool ShouldISupport(const WorldModel& world, PredicateMemory* memory);
/// This robot runs and no other field robot of the team is active (thesis
/// 3.4.1: no partner can answer a request).
bool OnlyRobotRunning(const WorldModel& world, PredicateMemory* memory);

}  // namespace petrel::wisdom::predicates
