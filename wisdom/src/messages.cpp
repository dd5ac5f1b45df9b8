#include <array>

#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/referee_command.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::wisdom {

const char* SyncFlagName(SyncFlag flag) {
  switch (flag) {
    case SyncFlag::kReady2Receive: return "Ready2Receive";
    case SyncFlag::kFoulTaken: return "FoulTaken";
    case SyncFlag::kPassDone: return "PassDone";
    case SyncFlag::kDynamicPassEnded: return "DynamicPassEnded";
    case SyncFlag::kPenaltyTaken: return "PenaltyTaken";
    case SyncFlag::kDoingShortPass: return "DoingShortPass";
    case SyncFlag::kDoingLongPass: return "DoingLongPass";
    case SyncFlag::kWeWantLongPass: return "WeWantLongPass";
    case SyncFlag::kCommitted: return "Committed";
  }
  return "?";
}

bool operator==(const WorldInfo& a, const WorldInfo& b) {
  return a.team == b.team && a.robot == b.robot && a.sequence == b.sequence && a.stamp == b.stamp &&
         a.pose == b.pose && a.pose_covariance == b.pose_covariance && a.velocity == b.velocity &&
         a.angular_velocity == b.angular_velocity && a.target_pose == b.target_pose &&
         a.battery_level == b.battery_level && a.motors_on == b.motors_on &&
         a.running == b.running && a.kicker_operational == b.kicker_operational &&
         a.has_ball == b.has_ball && a.is_goalkeeper == b.is_goalkeeper && a.ball == b.ball &&
         a.obstacles == b.obstacles && a.role == b.role && a.behavior == b.behavior &&
         a.sync == b.sync && a.custom_flags == b.custom_flags && a.pass_outlook == b.pass_outlook;
}

const char* CommitmentKindName(CommitmentKind kind) {
  switch (kind) {
    case CommitmentKind::kRequest: return "REQUEST";
    case CommitmentKind::kAccept: return "ACCEPT";
    case CommitmentKind::kReject: return "REJECT";
    case CommitmentKind::kConfirm: return "CONFIRM";
    case CommitmentKind::kCommitted: return "COMMITTED";
    case CommitmentKind::kStopped: return "STOPPED";
  }
  return "?";
}

const char* RelationalBehaviorName(RelationalBehavior behavior) {
  switch (behavior) {
    case RelationalBehavior::kStaticPass: return "StaticPass";
    case RelationalBehavior::kShortPass: return "ShortPass";
    case RelationalBehavior::kLongPass: return "LongPass";
    case RelationalBehavior::kCustom: return "Custom";
  }
  return "?";
}

bool operator==(const CommitmentMessage& a, const CommitmentMessage& b) {
  return a.team == b.team && a.sender == b.sender && a.addressee == b.addressee &&
         a.kind == b.kind && a.behavior == b.behavior && a.custom_behavior == b.custom_behavior &&
         a.attempt == b.attempt && a.requester == b.requester && a.partner_rank == b.partner_rank &&
         a.sequence == b.sequence && a.stamp == b.stamp;
}

namespace {
// Indexed by RefereeCommandKind; the spelling of the RefBox.
constexpr std::array<const char*, kNumRefereeCommands> kRefereeNames = {
    "STOP",
    "START",
    "WELCOME",
    "RESET",
    "TESTMODE_ON",
    "TESTMODE_OFF",
    "YELLOW_CARD",
    "RED_CARD",
    "DOUBLE_YELLOW",
    "FIRST_HALF",
    "SECOND_HALF",
    "FIRST_HALF_OVERTIME",
    "SECOND_HALF_OVERTIME",
    "HALF_TIME",
    "END_PART",
    "END_GAME",
    "GAMEOVER",
    "PARK",
    "GOAL",
    "SUBGOAL",
    "KICKOFF",
    "FREEKICK",
    "GOALKICK",
    "THROWIN",
    "CORNER",
    "PENALTY",
    "DROP_BALL",
    "REPAIR",
    "REPAIR_END",
    "SUBSTITUTION",
    "IS_ALIVE",
};
static_assert(static_cast<int>(RefereeCommandKind::kIsAlive) + 1 == kNumRefereeCommands);
}  // namespace

const char* RefereeCommandName(RefereeCommandKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  return i < kRefereeNames.size() ? kRefereeNames[i] : "?";
}

std::optional<RefereeCommandKind> ParseRefereeCommand(std::string_view name) {
  for (std::size_t i = 0; i < kRefereeNames.size(); ++i) {
    if (name == kRefereeNames[i]) return static_cast<RefereeCommandKind>(i);
  }
  return std::nullopt;
}

bool RefereeCommandNamesRobot(RefereeCommandKind kind) {
  switch (kind) {
    case RefereeCommandKind::kIsAlive:
    case RefereeCommandKind::kSubstitution:
    case RefereeCommandKind::kYellowCard:
    case RefereeCommandKind::kRedCard:
    case RefereeCommandKind::kDoubleYellow:
    case RefereeCommandKind::kRepair: return true;
    default: return false;
  }
}

}  // namespace petrel::wisdom
