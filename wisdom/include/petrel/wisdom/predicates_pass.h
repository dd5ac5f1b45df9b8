#pragma once
/// @file
/// Predicates of the dynamic pass (thesis 3.4.2, tables 16 and 17) and of the
/// synchronism points of both passes.

#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::wisdom::predicates {

/// Idle, and a teammate's request for a short or long pass is pending.
bool DynamicPassRequest(const WorldModel& world, PredicateMemory* memory);
/// Table 16, pre-conditions to request: the game runs, last was a dropped ball
/// (and no short pass completed since), and this robot has held the ball for
/// PredicateThresholds::short_pass_hold (a touch is not possession).
bool ShortPassConditionsOK(const WorldModel& world, PredicateMemory* memory);
/// Table 17, pre-conditions to request: WeWantLongPass, the game runs, a
/// teammate holds the ball, this robot is between long_pass_min_distance and
/// long_pass_max_distance from it, with no opponent obstacle between them nor
/// towards the opponent goal; the geometry held within long_pass_release
/// (lanes flicker with the opponents' estimates).
bool LongPassConditionsOK(const WorldModel& world, PredicateMemory* memory);
/// The conditions of the pass this robot would initiate: the short pass for
/// the Attacker, the long pass for a Supporter (fixed roles).
bool DynamicPassConditionsOK(const WorldModel& world, PredicateMemory* memory);
/// The Attacker's choice when its dynamic pass starts (issue 16: more than one
/// behaviour per situation): a short pass is at least as likely to succeed as
/// a long one to the receiver it would have (the nearest active field
/// teammate), by the GSPN table (pass_choice.h) or the configured policy.
/// Remembers the choice in PredicateMemory::pass_outlook.
bool ShortPassMoreLikely(const WorldModel& world, PredicateMemory* memory);
/// Tables 16 and 17, conditions to accept the pending dynamic-pass request:
/// short, this robot is SecondClosestToBall; long asked for by a Supporter
/// (the requester has no ball), this robot has the ball and an opponent
/// obstacle lies within goal_blocked_range towards the goal; long asked for by
/// the teammate with the ball (an Attacker that chose it), this robot is
/// SecondClosestToBall, as for a short one.
bool DynamicPassAcceptConditionsOK(const WorldModel& world, PredicateMemory* memory);
/// This robot or its partner raised DoingShortPass in this attempt.
bool DoingShortPass(const WorldModel& world, PredicateMemory* memory);
/// This robot or its partner raised DoingLongPass in this attempt.
bool DoingLongPass(const WorldModel& world, PredicateMemory* memory);
/// The partner raised Ready2Receive in this attempt (first synchronism point).
bool PartnerReady2Receive(const WorldModel& world, PredicateMemory* memory);
/// The partner (or this robot) raised PassDone in this attempt.
bool PassDone(const WorldModel& world, PredicateMemory* memory);
/// Heading towards the partner within the heading tolerance (hysteresis).
bool IsTurnedToPartner(const WorldModel& world, PredicateMemory* memory);
/// This robot or its partner raised DynamicPassEnded in this attempt.
bool DynamicPassEnded(const WorldModel& world, PredicateMemory* memory);
/// Committed for longer than dynamic_pass_time.
bool DynamicPassTimeOver(const WorldModel& world, PredicateMemory* memory);
/// An opponent is at the ball (its centre within opponent_at_ball_on of the
/// team's ball, hysteresis), nearer to it than every robot of ours, the ball
/// is not rolling (below opponent_ball_max_speed: a pass rolling past an
/// opponent is nobody's) and no robot of ours holds it: the ball was lost.
bool OpponentHasBall(const WorldModel& world, PredicateMemory* memory);
/// The dynamic pass must be interrupted: no attempt, GameIsStopped, a set
/// piece announced or the referee changed the situation, the time is over,
/// the partner stopped or is not committed, before PassDone nobody in the
/// team knows the ball any more, or the conditions of the pass are gone for
/// good: an opponent has the ball (OpponentHasBall; 3.4.2).
bool StopDynamicPass(const WorldModel& world, PredicateMemory* memory);

}  // namespace petrel::wisdom::predicates
