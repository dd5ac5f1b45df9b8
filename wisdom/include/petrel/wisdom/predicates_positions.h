#pragma once
/// @file
/// "The robot is at ..." predicates, the end conditions of the Move2...
/// actions (thesis 3.3, Figure 14). Each tests the target of positions.h with
/// the position and heading tolerances of PredicateThresholds (hysteresis).

#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::wisdom::predicates {

/// At DribblePosition(): behind the ball, facing the opponent goal.
bool IsAtDribblePosition(const WorldModel& world, PredicateMemory* memory);
/// At TakeFoulPosition(): close to the ball, facing the receiver.
bool IsAtTakeFoulPosition(const WorldModel& world, PredicateMemory* memory);
/// At ReceiveFoulPosition(): towards the field centre from the ball, facing it.
bool IsAtReceiveFoulPosition(const WorldModel& world, PredicateMemory* memory);
/// At StartPosition() (position only).
bool IsAtStartPosition(const WorldModel& world, PredicateMemory* memory);
/// At DefenderPosition() of this robot's goal rank (position only).
bool IsAtDefenderPosition(const WorldModel& world, PredicateMemory* memory);
/// At MidfieldPosition() (position only).
bool IsAtMidfield(const WorldModel& world, PredicateMemory* memory);
/// Inside the opponent penalty area grown by area_margin (its edge counts).
bool IsAtOppPenaltyArea(const WorldModel& world, PredicateMemory* memory);
/// Inside our penalty area grown by area_margin.
bool IsAtOwnPenaltyArea(const WorldModel& world, PredicateMemory* memory);
/// At the search posture of each corner (BehaviorFindBallInCorner).
bool IsAtOppLeftCorner(const WorldModel& world, PredicateMemory* memory);
bool IsAtOppRightCorner(const WorldModel& world, PredicateMemory* memory);
bool IsAtOwnLeftCorner(const WorldModel& world, PredicateMemory* memory);
bool IsAtOwnRightCorner(const WorldModel& world, PredicateMemory* memory);
/// Facing the opponent goal's centre with the ball ahead (or held), heading
/// band heading_tolerance_on / _off for both bearings: the end of
/// TurnAroundBallToOppGoal (BehaviorFoulTakerAlone, BehaviorPenaltyTaker).
/// False while nobody knows the ball.
bool IsTurnedToOppGoal(const WorldModel& world, PredicateMemory* memory);
/// At DynamicPassReceivePosition() (BehaviorDynamicPassReceiver).
bool IsAtDynamicPassReceivePosition(const WorldModel& world, PredicateMemory* memory);

}  // namespace petrel::wisdom::predicates
