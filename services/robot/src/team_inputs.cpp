#include "petrel/robot/team_inputs.h"

namespace petrel::robot {

atlas::SetPiece SetPieceOf(wisdom::SetPieceType type) {
  using wisdom::SetPieceType;
  switch (type) {
    case SetPieceType::kNone: return atlas::SetPiece::kNone;
    case SetPieceType::kKickOff: return atlas::SetPiece::kKickOff;
    case SetPieceType::kFreeKick: return atlas::SetPiece::kFreeKick;
    case SetPieceType::kGoalKick: return atlas::SetPiece::kGoalKick;
    case SetPieceType::kThrowIn: return atlas::SetPiece::kThrowIn;
    case SetPieceType::kCorner: return atlas::SetPiece::kCornerKick;
    case SetPieceType::kPenalty: return atlas::SetPiece::kPenalty;
    case SetPieceType::kDroppedBall: return atlas::SetPiece::kDropBall;
  }
  return atlas::SetPiece::kNone;
}

atlas::TeamInputs TeamInputsOf(const wisdom::WorldModel& world, const RobotTick& tick) {
  atlas::TeamInputs in;
  for (const auto& [number, record] : world.teammates()) {
    if (world.IsFresh(record)) in.teammates.push_back(record.info);
  }
  in.role =
      world.IsGoalkeeper(world.robot()) ? atlas::Role::kGoalkeeper : atlas::RoleFromName(tick.role);
  const wisdom::RefereeState& referee = world.referee();
  in.set_piece = SetPieceOf(referee.set_piece());
  in.set_piece_ours = referee.set_piece_side() == wisdom::Side::kOurs;
  const BodyDirectives& d = tick.directives;
  if (d.partner >= 0) in.partner = d.partner;
  in.pass = d.short_pass  ? atlas::PassKind::kShort
            : d.long_pass ? atlas::PassKind::kLong
                          : atlas::PassKind::kNone;
  in.thresholds = world.thresholds();
  in.targets.dribble = d.dribble;
  in.targets.take_foul = d.take_foul;
  in.targets.receive_foul = d.receive_foul;
  in.targets.defender = d.defender;
  in.targets.dynamic_pass_receive = d.dynamic_pass_receive;
  return in;
}

}  // namespace petrel::robot
