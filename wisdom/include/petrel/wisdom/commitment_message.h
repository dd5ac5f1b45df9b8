#pragma once
/// @file
/// CommitmentMessage: the explicit communication of the commitment protocol
/// (thesis 2.5.1-2.5.3, 3.4.2) between teammates.

#include <cstdint>
#include <string>

#include "petrel/wisdom/clock.h"

namespace petrel::wisdom {

/// The step of the protocol a message carries.
enum class CommitmentKind : std::uint8_t {
  kRequest,    ///< R1 asks the team for a partner (step 1)
  kAccept,     ///< R2 can take part (step 2)
  kReject,     ///< R1 turns down a candidate (step 4; dynamic pass: sent with kCommitted)
  kConfirm,    ///< R1 confirms the chosen partner (step 4; static pass only)
  kCommitted,  ///< the sender is committed (steps 5-7)
  kStopped,    ///< the sender ended its commitment: <Partner>StoppedCommitment (2.5.3)
};
const char* CommitmentKindName(CommitmentKind kind);

/// The relational behaviour a commitment is for.
enum class RelationalBehavior : std::uint8_t {
  kStaticPass,  ///< a set piece taken by two robots (thesis 3.4.1)
  kShortPass,   ///< dynamic pass after a dropped ball (table 16)
  kLongPass,    ///< spontaneous dynamic pass (table 17)
  kCustom,      ///< named by CommitmentMessage::custom_behavior
};
const char* RelationalBehaviorName(RelationalBehavior behavior);
/// kShortPass or kLongPass (thesis 3.4.2).
constexpr bool IsDynamicPass(RelationalBehavior b) {
  return b == RelationalBehavior::kShortPass || b == RelationalBehavior::kLongPass;
}

/// Addressee meaning "every teammate".
inline constexpr int kBroadcast = 0xFFFF;

/// One message of the commitment protocol. Messages of an older attempt than the
/// one a robot is in are ignored, so every attempt carries its id.
struct CommitmentMessage {
  std::string team;            ///< sender's team
  int sender = 0;              ///< sender's robot number
  int addressee = kBroadcast;  ///< a robot number, or kBroadcast
  CommitmentKind kind = CommitmentKind::kRequest;
  RelationalBehavior behavior = RelationalBehavior::kStaticPass;
  std::string custom_behavior;  ///< the behaviour's name when behavior == kCustom
  std::uint32_t attempt = 0;    ///< id of the attempt, chosen by the requester (R1)
  int requester = 0;            ///< robot number of R1: (requester, attempt) names the attempt
  /// CONFIRM of a static pass with several receivers: the addressee's place in
  /// R1's order of partners (0: the pass target, 1: the fallback); 0 otherwise.
  /// Below 256, like a robot number.
  int partner_rank = 0;
  std::uint64_t sequence = 0;  ///< incremented by the sender for every message
  Time stamp{0};               ///< sender's clock when sent

  bool IsFor(int robot) const { return addressee == kBroadcast || addressee == robot; }
  friend bool operator==(const CommitmentMessage& a, const CommitmentMessage& b);
  friend bool operator!=(const CommitmentMessage& a, const CommitmentMessage& b) {
    return !(a == b);
  }
};

}  // namespace petrel::wisdom
