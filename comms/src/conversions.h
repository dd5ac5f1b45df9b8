#pragma once
// Conversions between the plain message types and the fastddsgen types. Private
// to comms: nothing above comms sees a generated type.

#include <optional>
#include <string>

#include "Commitment.h"
#include "CommitmentPubSubTypes.h"
#include "Devices.h"
#include "DevicesPubSubTypes.h"
#include "NetState.h"
#include "NetStatePubSubTypes.h"
#include "Referee.h"
#include "RefereePubSubTypes.h"
#include "Sim.h"
#include "SimPubSubTypes.h"
#include "WorldInfo.h"
#include "WorldInfoPubSubTypes.h"
#include "petrel/comms/sim_messages.h"
#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/device_messages.h"
#include "petrel/wisdom/net_state_message.h"
#include "petrel/wisdom/referee_command.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::comms::internal {

// Every To* throws CommsError when a value does not fit its wire type (a string
// or sequence above its IDL bound, a number out of range): nothing is truncated.
void ToIdl(const wisdom::WorldInfo& in, idl::WorldInfo* out);
void ToIdl(const wisdom::CommitmentMessage& in, idl::CommitmentMessage* out);
void ToIdl(const wisdom::RefereeCommand& in, idl::RefereeCommand* out);
void ToIdl(const wisdom::WheelVelocityCommand& in, idl::WheelVelocityCommand* out);
void ToIdl(const wisdom::KickerCommand& in, idl::KickerCommand* out);
void ToIdl(const wisdom::BallHandlerCommand& in, idl::BallHandlerCommand* out);
void ToIdl(const wisdom::OdometryReading& in, idl::OdometryReading* out);
void ToIdl(const wisdom::CameraFrame& in, idl::CameraFrame* out);
void ToIdl(const wisdom::CameraDetections& in, idl::CameraDetections* out);
void ToIdl(const wisdom::NetStateMessage& in, idl::NetState* out);
void ToIdl(const SimClockTick& in, idl::SimClock* out);
void ToIdl(const SimTickDone& in, idl::SimTickDone* out);
void ToIdl(const BallPlacement& in, idl::BallPlacement* out);
void ToIdl(const GroundTruth& in, idl::GroundTruth* out);

/// Robot numbers on the wire are 0..kMaxRobot (ParticipantConfig::robot's range).
inline constexpr int kMaxRobot = 255;

/// What is wrong with a received sample, for the log line that drops it.
struct Flaw {
  std::string field;     ///< e.g. "WorldInfo.obstacles[3].position.x"
  std::string value;     ///< what it held, e.g. "nan"
  std::string expected;  ///< e.g. "a finite number"
};

/// What a receiver checks samples against beyond their types.
struct ReceiveLimits {
  /// The receiver's team: the team size applies to samples of this team. Empty:
  /// no team size check.
  std::string team;
  /// Robots in that team (numbers 0..team_size-1); 0: unknown, robot numbers
  /// are only checked against 0..kMaxRobot.
  int team_size = 0;
  /// A stamp_ns later than this is refused (the receiver's clock plus the
  /// lead it allows). Time::max(): stamps are not checked.
  wisdom::Time latest_stamp = wisdom::Time::max();
};

/// Every FromIdl converts a received sample into @p out and checks it on the
/// way: enums in range, sequences within their IDL bound, robot numbers in
/// 0..kMaxRobot (and below limits.team_size for the receiver's team), every
/// pose, velocity and measurement finite, stamp_ns at most limits.latest_stamp
/// (topics stamped with the sender's clock; the simulator's own times are its
/// clock and are not checked). Returns the first flaw found (then @p out is
/// partly written and must be dropped), or nullopt for a good sample. Strings
/// over their bound cannot be seen here (the generated code truncates them):
/// CheckedPubSubType catches those.
std::optional<Flaw> FromIdl(const idl::WorldInfo& in, const ReceiveLimits& limits,
                            wisdom::WorldInfo* out);
std::optional<Flaw> FromIdl(const idl::CommitmentMessage& in, const ReceiveLimits& limits,
                            wisdom::CommitmentMessage* out);
std::optional<Flaw> FromIdl(const idl::RefereeCommand& in, const ReceiveLimits& limits,
                            wisdom::RefereeCommand* out);
std::optional<Flaw> FromIdl(const idl::WheelVelocityCommand& in, const ReceiveLimits& limits,
                            wisdom::WheelVelocityCommand* out);
std::optional<Flaw> FromIdl(const idl::KickerCommand& in, const ReceiveLimits& limits,
                            wisdom::KickerCommand* out);
std::optional<Flaw> FromIdl(const idl::BallHandlerCommand& in, const ReceiveLimits& limits,
                            wisdom::BallHandlerCommand* out);
std::optional<Flaw> FromIdl(const idl::OdometryReading& in, const ReceiveLimits& limits,
                            wisdom::OdometryReading* out);
std::optional<Flaw> FromIdl(const idl::CameraFrame& in, const ReceiveLimits& limits,
                            wisdom::CameraFrame* out);
std::optional<Flaw> FromIdl(const idl::CameraDetections& in, const ReceiveLimits& limits,
                            wisdom::CameraDetections* out);
std::optional<Flaw> FromIdl(const idl::NetState& in, const ReceiveLimits& limits,
                            wisdom::NetStateMessage* out);
std::optional<Flaw> FromIdl(const idl::SimClock& in, const ReceiveLimits& limits,
                            SimClockTick* out);
std::optional<Flaw> FromIdl(const idl::SimTickDone& in, const ReceiveLimits& limits,
                            SimTickDone* out);
std::optional<Flaw> FromIdl(const idl::BallPlacement& in, const ReceiveLimits& limits,
                            BallPlacement* out);
std::optional<Flaw> FromIdl(const idl::GroundTruth& in, const ReceiveLimits& limits,
                            GroundTruth* out);

/// What the last CheckedPubSubType::deserialize on this thread found wrong
/// with the bytes themselves; nullopt when they were a whole sample.
std::optional<Flaw>& LastWireFlaw();

/// The generated TopicDataType @p PubSub of @p Wire, telling what its
/// deserialisation hides: the generated code silently truncates a string over
/// its bound (and one with a NUL inside), and reports bytes that end early only
/// by returning false, which Fast DDS turns into a lost sample. Here the
/// sample's fields must account for every byte of the payload (up to the 3
/// bytes of padding a writer may add), and any failure is recorded in
/// LastWireFlaw() while deserialize returns true, so the reader drops the
/// sample itself, counting it and naming its writer. Fast DDS deserialises
/// in the thread that takes the sample, so the record is read right after
/// the take.
template <typename PubSub, typename Wire>
class CheckedPubSubType : public PubSub {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    std::optional<Flaw>& flaw = LastWireFlaw();
    flaw.reset();
    bool ok = false;
    try {
      ok = payload->length >= 4 && PubSub::deserialize(payload, data);
    } catch (const std::exception& e) {
      // A sequence length far beyond the payload: the generated code resizes
      // to it before it reads (std::bad_alloc, std::length_error).
      flaw = Flaw{"payload", e.what(), "a CDR sample of " + std::string(PubSub::getName())};
      return true;
    }
    if (!ok) {
      flaw = Flaw{"payload", std::to_string(payload->length) + " bytes ending inside the sample",
                  "a whole CDR sample of " + std::string(PubSub::getName())};
      return true;
    }
    const std::size_t used = 4 + Wire::getCdrSerializedSize(*static_cast<Wire*>(data));
    if (payload->length > used + 3) {
      flaw = Flaw{std::string(PubSub::getName()) + "'s strings",
                  std::to_string(payload->length - used) + " bytes more than its fields hold",
                  "every string within its IDL bound, without a NUL inside"};
    }
    return true;
  }
};

// The generated type and its TopicDataType for each plain type.
template <typename T>
struct WireType;
#define PETREL_WIRE_TYPE(Plain, Idl)                                   \
  template <>                                                          \
  struct WireType<Plain> {                                             \
    using Type = idl::Idl;                                             \
    using PubSubType = idl::Idl##PubSubType;                           \
    using Checked = CheckedPubSubType<idl::Idl##PubSubType, idl::Idl>; \
  }
PETREL_WIRE_TYPE(wisdom::WorldInfo, WorldInfo);
PETREL_WIRE_TYPE(wisdom::CommitmentMessage, CommitmentMessage);
PETREL_WIRE_TYPE(wisdom::RefereeCommand, RefereeCommand);
PETREL_WIRE_TYPE(wisdom::WheelVelocityCommand, WheelVelocityCommand);
PETREL_WIRE_TYPE(wisdom::KickerCommand, KickerCommand);
PETREL_WIRE_TYPE(wisdom::BallHandlerCommand, BallHandlerCommand);
PETREL_WIRE_TYPE(wisdom::OdometryReading, OdometryReading);
PETREL_WIRE_TYPE(wisdom::CameraFrame, CameraFrame);
PETREL_WIRE_TYPE(wisdom::CameraDetections, CameraDetections);
PETREL_WIRE_TYPE(wisdom::NetStateMessage, NetState);
PETREL_WIRE_TYPE(SimClockTick, SimClock);
PETREL_WIRE_TYPE(GroundTruth, GroundTruth);
PETREL_WIRE_TYPE(BallPlacement, BallPlacement);
PETREL_WIRE_TYPE(SimTickDone, SimTickDone);
#undef PETREL_WIRE_TYPE

}  // namespace petrel::comms::internal
