#pragma once
// Conversions between the plain message types and the fastddsgen types. Private
// to comms: nothing above comms sees a generated type.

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
void FromIdl(const idl::WorldInfo& in, wisdom::WorldInfo* out);
void ToIdl(const wisdom::CommitmentMessage& in, idl::CommitmentMessage* out);
void FromIdl(const idl::CommitmentMessage& in, wisdom::CommitmentMessage* out);
void ToIdl(const wisdom::RefereeCommand& in, idl::RefereeCommand* out);
void FromIdl(const idl::RefereeCommand& in, wisdom::RefereeCommand* out);
void ToIdl(const wisdom::WheelVelocityCommand& in, idl::WheelVelocityCommand* out);
void FromIdl(const idl::WheelVelocityCommand& in, wisdom::WheelVelocityCommand* out);
void ToIdl(const wisdom::KickerCommand& in, idl::KickerCommand* out);
void FromIdl(const idl::KickerCommand& in, wisdom::KickerCommand* out);
void ToIdl(const wisdom::BallHandlerCommand& in, idl::BallHandlerCommand* out);
void FromIdl(const idl::BallHandlerCommand& in, wisdom::BallHandlerCommand* out);
void ToIdl(const wisdom::OdometryReading& in, idl::OdometryReading* out);
void FromIdl(const idl::OdometryReading& in, wisdom::OdometryReading* out);
void ToIdl(const wisdom::CameraFrame& in, idl::CameraFrame* out);
void FromIdl(const idl::CameraFrame& in, wisdom::CameraFrame* out);
void ToIdl(const wisdom::CameraDetections& in, idl::CameraDetections* out);
void FromIdl(const idl::CameraDetections& in, wisdom::CameraDetections* out);
void ToIdl(const wisdom::NetStateMessage& in, idl::NetState* out);
void FromIdl(const idl::NetState& in, wisdom::NetStateMessage* out);
void ToIdl(const SimClockTick& in, idl::SimClock* out);
void FromIdl(const idl::SimClock& in, SimClockTick* out);
void ToIdl(const SimTickDone& in, idl::SimTickDone* out);
void FromIdl(const idl::SimTickDone& in, SimTickDone* out);
void ToIdl(const BallPlacement& in, idl::BallPlacement* out);
void FromIdl(const idl::BallPlacement& in, BallPlacement* out);
void ToIdl(const GroundTruth& in, idl::GroundTruth* out);
void FromIdl(const idl::GroundTruth& in, GroundTruth* out);

// The generated type and its TopicDataType for each plain type.
template <typename T>
struct WireType;
#define PETREL_WIRE_TYPE(Plain, Idl)         \
  template <>                                \
  struct WireType<Plain> {                   \
    using Type = idl::Idl;                   \
    using PubSubType = idl::Idl##PubSubType; \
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
