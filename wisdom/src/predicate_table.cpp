#include "petrel/wisdom/predicate_table.h"

#include <stdexcept>

#include "petrel/wisdom/predicates_ball.h"
#include "petrel/wisdom/predicates_commitment.h"
#include "petrel/wisdom/predicates_pass.h"
#include "petrel/wisdom/predicates_positions.h"
#include "petrel/wisdom/predicates_roles.h"
#include "petrel/wisdom/predicates_set_pieces.h"

namespace petrel::wisdom {

namespace p = predicates;

const std::vector<PredicateInfo>& AllPredicates() {
  static const std::vector<PredicateInfo> kTable = {
      //---- TeamOrganizer (3.2.1) ----
      {"IsRunning", "motors on and the robot plays", "3.2.1", &p::IsRunning},
      {"IsGoalkeeper", "this robot is the goalkeeper", "3.2.1", &p::IsGoalkeeper},
      {"ClosestToBall", "sees the ball and is the field robot closest to it (margin)", "3.2.1",
       &p::ClosestToBall},
      {"SecondClosestToBall", "second field robot closest to the ball (margin)", "3.2.1",
       &p::SecondClosestToBall},
      {"AmIDefender", "among the num_defenders field robots closest to our goal", "3.2.1",
       &p::AmIDefender},
      {"ShouldIGo", "role Attacker: ClosestToBall; fixed during set pieces and passes", "3.2.1",
       &p::ShouldIGo},
      {"ShouldIDefend", "role Defender: AmIDefender and neither first nor second to the ball",
       "3.2.1", &p::ShouldIDefend},
      {"ShouldISupport", "role Supporter: SecondClosestToBall or neither Attacker nor Defender",
       "3.2.1", &p::ShouldISupport},
      {"OnlyRobotRunning", "no other field robot of the team is active", "3.4.1",
       &p::OnlyRobotRunning},

      //---- game state and set pieces (3.2.2, 3.4.1) ----
      {"GameIsStarted", "START: the game runs", "3.2.2", &p::GameIsStarted},
      {"GameIsStopped", "STOP: the play is halted (false during a set piece)", "3.2.2",
       &p::GameIsStopped},
      {"GameIsParked", "PARK until the next set piece or START", "RefBox", &p::GameIsParked},
      {"GameIsOver", "END_GAME or GAMEOVER", "RefBox", &p::GameIsOver},
      {"HalfTime", "the referee called HALF_TIME", "RefBox", &p::HalfTime},
      {"DroppedBall", "DROP_BALL announced, until START", "3.2.2", &p::DroppedBall},
      {"LastWasDroppedBall", "the last set piece was a dropped ball (held through START)",
       "table 16", &p::LastWasDroppedBall},
      {"OurKickOff", "our kickoff, until it ends", "3.2.2", &p::OurKickOff},
      {"OppKickOff", "the opponent's kickoff, until it ends", "3.2.2", &p::OppKickOff},
      {"OurFreeKick", "our free kick, until it ends", "3.2.2", &p::OurFreeKick},
      {"OppFreeKick", "the opponent's free kick, until it ends", "3.2.2", &p::OppFreeKick},
      {"OurGoalKick", "our goal kick, until it ends", "3.2.2", &p::OurGoalKick},
      {"OppGoalKick", "the opponent's goal kick, until it ends", "3.2.2", &p::OppGoalKick},
      {"OurThrowIn", "our throw-in, until it ends", "3.2.2", &p::OurThrowIn},
      {"OppThrowIn", "the opponent's throw-in, until it ends", "3.2.2", &p::OppThrowIn},
      {"OurCornerKick", "our corner kick, until it ends", "3.2.2", &p::OurCornerKick},
      {"OppCornerKick", "the opponent's corner kick, until it ends", "3.2.2", &p::OppCornerKick},
      {"OurPenalty", "our penalty, until it ends", "3.4.1", &p::OurPenalty},
      {"OppPenalty", "the opponent's penalty, until it ends", "3.4.1", &p::OppPenalty},
      {"OurFoul", "any of our set pieces, until it ends", "3.2.2", &p::OurFoul},
      {"OppFoul", "any of the opponent's set pieces, until it ends", "3.2.2", &p::OppFoul},
      {"FoulSituation", "any set piece (not the dropped ball), until it ends", "3.2.2",
       &p::FoulSituation},
      {"OurFoulTaken", "a teammate or this robot raised FoulTaken (PenaltyTaken at a penalty)",
       "3.4.1", &p::OurFoulTaken},
      {"OppFoulTaken", "after START of their set piece the ball moved (latched)", "3.2.2",
       &p::OppFoulTaken},
      {"FoulTimeExpiring", "the set-piece timer after START ran out", "3.2.2",
       &p::FoulTimeExpiring},
      {"FoulSituationEnded", "OurFoulTaken or OppFoulTaken or FoulTimeExpiring", "3.2.2",
       &p::FoulSituationEnded},
      {"PenaltyTaken", "at our penalty, PenaltyTaken was raised", "3.4.1", &p::PenaltyTaken},
      {"ShouldITakeFoul", "our set piece and the fixed role is Attacker", "3.2.2",
       &p::ShouldITakeFoul},
      {"ShouldIReceiveFoul",
       "our set piece, fixed role Supporter, second closest to the ball; or the fallback "
       "receiver (static_pass_receivers 2)",
       "3.2.2", &p::ShouldIReceiveFoul},
      {"ShouldIFindFoulPosition",
       "nobody knows the ball in a searched set piece; this robot searches", "3.2.2",
       &p::ShouldIFindFoulPosition},
      {"Ready2ReceiveFoul", "the receiver raised Ready2Receive", "3.4.1", &p::Ready2ReceiveFoul},
      {"FoulPassLaneClear",
       "the lane from the ball to the static-pass partner is clear: pass at once, else dribble "
       "first (issue 16)",
       "(issue 16)", &p::FoulPassLaneClear},
      {"FallbackPassLaneClear",
       "the second receiver of a static pass of three robots is ready and its lane is clear "
       "(issue 16)",
       "(issue 16)", &p::FallbackPassLaneClear},
      {"StopFoulCommitment", "stop the static pass: stopped, time out, partner gone", "3.4.1",
       &p::StopFoulCommitment},

      //---- the ball and the robot (3.3) ----
      {"SeeBall", "this robot's own ball estimate is good (hysteresis)", "2.3, 3.3", &p::SeeBall},
      {"BallPositionKnown", "this robot or an active teammate knows the ball", "3.2.1",
       &p::BallPositionKnown},
      {"HasBall", "the ball handler holds the ball (short release delay)", "2.3, 3.3", &p::HasBall},
      {"CloseToBall", "the ball is within close_to_ball (hysteresis)", "3.4.2", &p::CloseToBall},
      {"KickerOn", "the kicker is operational", "3.3", &p::KickerOn},
      {"ShootingOpportunity", "has the ball, in range, aimed inside the posts, lane clear", "3.3",
       &p::ShootingOpportunity},
      {"ClearanceOpportunity",
       "pressed short of 3 m before their goal line, facing it: kick forward", "3.3 (beyond)",
       &p::ClearanceOpportunity},
      {"IsNearOppGoal", "within shooting range of the opponent goal (hysteresis)", "3.3",
       &p::IsNearOppGoal},
      {"BallInOppGoalArea", "the ball is in the opponent goal area (hysteresis)", "3.2.2",
       &p::BallInOppGoalArea},
      {"BallCloseToOwnGoal", "the ball is near our goal: the supporter engages it", "3.3",
       &p::BallCloseToOwnGoal},
      {"BallShotAtOwnGoal", "the ball rolls at our goal mouth: the keeper intercepts it",
       "(new: the goalkeeper)", &p::BallShotAtOwnGoal},
      {"AttackerHasBall", "an active teammate holds the ball", "3.3", &p::AttackerHasBall},
      {"BallInOurPossession", "this robot or a teammate holds the ball", "table 17",
       &p::BallInOurPossession},
      {"WeWantLongPass", "the team wants long passes", "3.3", &p::WeWantLongPass},
      {"ShouldFindPassPosition", "WeWantLongPass and a teammate holds the ball", "3.3",
       &p::ShouldFindPassPosition},

      //---- postures (3.3, Figure 14) ----
      {"IsAtDribblePosition", "behind the ball facing the opponent goal", "3.3",
       &p::IsAtDribblePosition},
      {"IsAtTakeFoulPosition", "close to the ball facing the receiver", "3.4.1",
       &p::IsAtTakeFoulPosition},
      {"IsAtReceiveFoulPosition", "towards the field centre from the ball, facing it", "3.4.1",
       &p::IsAtReceiveFoulPosition},
      {"IsAtStartPosition", "at the configured start position", "3.3", &p::IsAtStartPosition},
      {"IsAtDefenderPosition", "at the defender position of this robot's goal rank", "3.3",
       &p::IsAtDefenderPosition},
      {"IsAtMidfield", "at the centre spot, in our half", "3.3", &p::IsAtMidfield},
      {"IsAtOppPenaltyArea", "in or at the edge of the opponent penalty area", "3.3",
       &p::IsAtOppPenaltyArea},
      {"IsAtOwnPenaltyArea", "in or at the edge of our penalty area", "3.2.2",
       &p::IsAtOwnPenaltyArea},
      {"IsAtOppLeftCorner", "at the search posture of the opponent's left corner", "3.3",
       &p::IsAtOppLeftCorner},
      {"IsAtOppRightCorner", "at the search posture of the opponent's right corner", "3.3",
       &p::IsAtOppRightCorner},
      {"IsAtOwnLeftCorner", "at the search posture of our left corner", "3.3",
       &p::IsAtOwnLeftCorner},
      {"IsAtOwnRightCorner", "at the search posture of our right corner", "3.3",
       &p::IsAtOwnRightCorner},
      {"IsTurnedToOppGoal", "facing the opponent goal with the ball ahead (hysteresis)", "3.3",
       &p::IsTurnedToOppGoal},
      {"IsAtDynamicPassReceivePosition", "at the dynamic-pass receive posture", "3.4.2",
       &p::IsAtDynamicPassReceivePosition},

      //---- dynamic pass (3.4.2, tables 16-17) ----
      {"DynamicPassRequest", "idle, and a teammate's dynamic-pass request is pending", "3.4.2",
       &p::DynamicPassRequest},
      {"ShortPassConditionsOK", "game runs, last was a dropped ball, has the ball", "table 16",
       &p::ShortPassConditionsOK},
      {"LongPassConditionsOK", "WeWantLongPass, teammate has the ball, clear lanes", "table 17",
       &p::LongPassConditionsOK},
      {"DynamicPassConditionsOK", "the pass this robot's role initiates may be requested", "3.4.2",
       &p::DynamicPassConditionsOK},
      {"ShortPassMoreLikely",
       "the Attacker's choice: a short pass at least as likely to succeed as a long one (the "
       "GSPN table, or the configured policy)",
       "(issue 16)", &p::ShortPassMoreLikely},
      {"DynamicPassAcceptConditionsOK", "the pending dynamic-pass request may be accepted",
       "tables 16-17", &p::DynamicPassAcceptConditionsOK},
      {"DoingShortPass", "this robot or its partner raised DoingShortPass", "3.4.2",
       &p::DoingShortPass},
      {"DoingLongPass", "this robot or its partner raised DoingLongPass", "3.4.2",
       &p::DoingLongPass},
      {"PartnerReady2Receive", "the partner raised Ready2Receive", "3.4.2",
       &p::PartnerReady2Receive},
      {"PassDone", "the partner raised PassDone", "3.4.2", &p::PassDone},
      {"IsTurnedToPartner", "heading towards the partner (hysteresis)", "3.4.2",
       &p::IsTurnedToPartner},
      {"DynamicPassEnded", "this robot or its partner raised DynamicPassEnded", "3.4.2",
       &p::DynamicPassEnded},
      {"DynamicPassTimeOver", "committed longer than dynamic_pass_time", "3.4.2",
       &p::DynamicPassTimeOver},
      {"OpponentHasBall", "an opponent is at the ball and none of ours holds it", "3.4.2",
       &p::OpponentHasBall},
      {"StopDynamicPass", "interrupt the dynamic pass: stopped, time over, conditions gone",
       "3.4.2", &p::StopDynamicPass},

      //---- commitment protocol (2.5.1-2.5.3) ----
      {"RequestReceived", "idle, and a teammate's request is pending", "2.5.1 step 2",
       &p::RequestReceived},
      {"StaticPassRequest", "idle, and a teammate's static-pass request is pending", "3.4.1",
       &p::StaticPassRequest},
      {"AcceptReceived", "R1 got at least one ACCEPT", "2.5.1 step 3", &p::AcceptReceived},
      {"AcceptsCollected", "R1 took ACCEPTs for dynamic_pass_accept_window after the first",
       "3.4.2", &p::AcceptsCollected},
      {"ConfirmReceived", "R2 got CONFIRM", "2.5.1 step 5", &p::ConfirmReceived},
      {"RejectReceived", "R2 got REJECT", "2.5.1 step 5", &p::RejectReceived},
      {"CommittedReceived", "the partner's COMMITTED arrived", "2.5.1 steps 6-7",
       &p::CommittedReceived},
      {"RequestTimeExpired", "R1's wait for accepts is over", "2.5.1 step 3, 3.4.1",
       &p::RequestTimeExpired},
      {"ConfirmTimeExpired", "R2 waited confirm_wait in vain", "2.5.1 step 5",
       &p::ConfirmTimeExpired},
      {"CommittedTimeExpired", "the partner's COMMITTED did not come in time", "2.5.1 steps 6-7",
       &p::CommittedTimeExpired},
      {"CommittedPartner", "Committed<Partner>: both committed", "2.5.2", &p::CommittedPartner},
      {"NotCommittedPartner", "NotCommitted<Partner>: the partner is not committed any more",
       "2.5.2", &p::NotCommittedPartner},
      {"EndCommitmentMe", "EndCommitment<Me>: the relational behaviour is over for this robot",
       "2.5.2", &p::EndCommitmentMe},
      {"PartnerStoppedCommitment", "<Partner>StoppedCommitment: the partner sent STOPPED", "2.5.3",
       &p::PartnerStoppedCommitment},
  };
  return kTable;
}

const PredicateInfo* FindPredicate(std::string_view name) {
  for (const PredicateInfo& info : AllPredicates()) {
    if (name == info.name) return &info;
  }
  return nullptr;
}

std::function<bool()> BindPredicate(const PredicateInfo& info, const WorldModel& world,
                                    PredicateMemory* memory) {
  if (memory == nullptr) throw std::invalid_argument("BindPredicate: memory must not be null");
  const PredicateFn fn = info.evaluate;
  const WorldModel* w = &world;
  return [fn, w, memory] { return fn(*w, memory); };
}

}  // namespace petrel::wisdom
