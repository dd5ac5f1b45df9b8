#pragma once
/// @file
/// Predicates of the game state and the set pieces (thesis 3.2.2, 3.4.1): the
/// referee state, one predicate per set-piece type and side, their aggregate
/// FoulSituation, its end, and who takes part in a static pass.

#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::wisdom::predicates {

//---- the referee state ---------------------------------------------------------
/// START was the last play command: the game runs (set piece being taken included).
bool GameIsStarted(const WorldModel& world, PredicateMemory* memory);
/// STOP (or a part/game transition, PARK) was the last play command; false
/// while a set piece is announced (thesis 3.4.1: both are false then).
bool GameIsStopped(const WorldModel& world, PredicateMemory* memory);
/// PARK, until the next set piece or START.
bool GameIsParked(const WorldModel& world, PredicateMemory* memory);
/// END_GAME or GAMEOVER.
bool GameIsOver(const WorldModel& world, PredicateMemory* memory);
/// HALF_TIME.
bool HalfTime(const WorldModel& world, PredicateMemory* memory);
/// DROP_BALL announced, until START.
bool DroppedBall(const WorldModel& world, PredicateMemory* memory);
/// The last set piece was a dropped ball and no STOP or set piece came since
/// (held through START; table 16's "last was a dropped ball").
bool LastWasDroppedBall(const WorldModel& world, PredicateMemory* memory);

//---- one predicate per set-piece type and side ------------------------------------
// Each is true from the announcement until STOP or FoulSituationEnded.
bool OurKickOff(const WorldModel& world, PredicateMemory* memory);
bool OppKickOff(const WorldModel& world, PredicateMemory* memory);
bool OurFreeKick(const WorldModel& world, PredicateMemory* memory);
bool OppFreeKick(const WorldModel& world, PredicateMemory* memory);
bool OurGoalKick(const WorldModel& world, PredicateMemory* memory);
bool OppGoalKick(const WorldModel& world, PredicateMemory* memory);
bool OurThrowIn(const WorldModel& world, PredicateMemory* memory);
bool OppThrowIn(const WorldModel& world, PredicateMemory* memory);
bool OurCornerKick(const WorldModel& world, PredicateMemory* memory);
bool OppCornerKick(const WorldModel& world, PredicateMemory* memory);
bool OurPenalty(const WorldModel& world, PredicateMemory* memory);
bool OppPenalty(const WorldModel& world, PredicateMemory* memory);
/// Any of our set pieces above.
bool OurFoul(const WorldModel& world, PredicateMemory* memory);
/// Any of the opponent's set pieces above.
bool OppFoul(const WorldModel& world, PredicateMemory* memory);
/// The aggregate: any set piece above (the dropped ball has its own predicate).
bool FoulSituation(const WorldModel& world, PredicateMemory* memory);

//---- the end of a set piece ---------------------------------------------------------
/// Our set piece was taken: this robot or a teammate raised FoulTaken in this
/// episode (SendFoulTaken), or PenaltyTaken at our penalty. Holds for the
/// episode (WorldModel::foul_taken_noted()).
bool OurFoulTaken(const WorldModel& world, PredicateMemory* memory);
/// The opponent's set piece was taken: after START the ball moved
/// ball_moved_distance from where it lay, for ball_moved_time. Latched.
bool OppFoulTaken(const WorldModel& world, PredicateMemory* memory);
/// The set-piece timer (7 s after START) has run out, minus foul_time_margin.
bool FoulTimeExpiring(const WorldModel& world, PredicateMemory* memory);
/// OurFoulTaken or OppFoulTaken or FoulTimeExpiring (thesis 3.2.2).
bool FoulSituationEnded(const WorldModel& world, PredicateMemory* memory);
/// At our penalty: this robot or a teammate raised PenaltyTaken (SendPenaltyTaken).
bool PenaltyTaken(const WorldModel& world, PredicateMemory* memory);

//---- who does what --------------------------------------------------------------------
/// Our set piece and this robot's fixed role is Attacker: it takes the foul
/// (macro TakeFoul, penalties included).
bool ShouldITakeFoul(const WorldModel& world, PredicateMemory* memory);
/// Our set piece, and this robot's fixed role is Supporter and it was second
/// closest to the ball when the role was fixed: it receives (macro ReceiveFoul).
/// Also the fallback receiver of a static pass of three robots (IAmFallbackReceiver).
bool ShouldIReceiveFoul(const WorldModel& world, PredicateMemory* memory);
/// Nobody in the team knows the ball, the situation is one the team searches
/// (dropped ball, our kickoff, a corner, our goal kick: thesis table 5; and,
/// beyond it, a free kick or a throw-in, docs/nets.md), and
/// this robot is a Defender or Supporter but not the defender closest to our
/// goal, who stays home.
bool ShouldIFindFoulPosition(const WorldModel& world, PredicateMemory* memory);
/// The receiver raised Ready2Receive: the partner in this commitment, or,
/// without a commitment, any fresh teammate in this episode.
bool Ready2ReceiveFoul(const WorldModel& world, PredicateMemory* memory);
/// The taker's choice when our set piece starts (issue 16: more than one
/// behaviour per situation): the commitment partner is fresh and no opponent
/// obstacle comes within its radius plus lane_clearance of the segment from the
/// team's ball to where the partner catches it (teammate_obstacle_radius in
/// front of it), so the ball is passed straight from the spot;
/// otherwise BehaviorFoulTaker dribbles first (Dribble2PassLane) until it holds.
/// False without a fresh partner or a known ball.
bool FoulPassLaneClear(const WorldModel& world, PredicateMemory* memory);
/// A static pass of three robots (static_pass_receivers 2): the taker has a
/// second partner (Commitment::fallback()), fresh, that raised Ready2Receive in
/// this attempt, and the lane to it is clear as FoulPassLaneClear reads it.
/// False with one receiver.
bool FallbackPassLaneClear(const WorldModel& world, PredicateMemory* memory);
/// This robot is the fallback receiver of our set piece: once confirmed, R1's
/// CONFIRM ranked it second (Commitment::confirm_rank()); before, with
/// static_pass_receivers 2 and the team knowing the ball, its fixed role is
/// Defender, not the one closest to our goal.
bool IAmFallbackReceiver(const WorldModel& world, PredicateMemory* memory);
/// The static-pass relational behaviour must stop: GameIsStopped,
/// FoulTimeExpiring, the referee changed the situation since the attempt
/// began, the partner stopped or is not committed (NotCommittedPartner).
bool StopFoulCommitment(const WorldModel& world, PredicateMemory* memory);

}  // namespace petrel::wisdom::predicates
