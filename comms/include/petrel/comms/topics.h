#pragma once
/// @file
/// Every topic of the bus: its name, which partition it travels in, and the
/// plain C++ type the rest of Petrel sees. The QoS of each is chosen for its job
/// (docs/qos.md) and can be overridden by an XML profile of the same name.

#include <array>
#include <string>
#include <string_view>

#include "petrel/comms/sim_messages.h"
#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/device_messages.h"
#include "petrel/wisdom/net_state_message.h"
#include "petrel/wisdom/referee_command.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::comms {

/// Where a topic travels. Partitions keep two teams on one domain apart and give
/// each robot's devices a private channel.
enum class TopicScope {
  kTeam,     ///< partition "petrel/team/<team>": teammates only
  kReferee,  ///< partition "petrel/referee": both teams hear the box
  kDevices,  ///< partition "petrel/robot/<team>/<robot>": one robot's devices
  kSim,      ///< partition "petrel/sim": the simulator's clock and ground truth
};

/// Identifies a topic.
enum class TopicId {
  kWorldInfo,
  kCommitment,
  kRefereeCommand,
  kWheelVelocityCommand,
  kKickerCommand,
  kBallHandlerCommand,
  kOdometry,
  kCameraFrame,
  kCameraDetections,
  kSimClock,
  kGroundTruth,
  kNetState,
  kBallPlacement,
  kSimTickDone,
};
inline constexpr int kNumTopics = 14;

/// Static description of a topic.
struct TopicInfo {
  TopicId id;
  const char* name;        ///< DDS topic name, e.g. "petrel/WorldInfo"
  const char* short_name;  ///< for configuration and logs, e.g. "world_info"
  TopicScope scope;
};

/// Descriptions of all topics, indexed by TopicId.
const std::array<TopicInfo, kNumTopics>& AllTopics();
/// The description of @p id.
const TopicInfo& GetTopicInfo(TopicId id);
/// The topic whose short_name or name is @p name; throws std::invalid_argument
/// listing the known names if there is none.
const TopicInfo& FindTopic(std::string_view name);

/// Maps a plain message type to its topic. Specialized below for every type.
template <typename T>
struct TopicOf;

#define PETREL_COMMS_TOPIC(Type, Id)            \
  template <>                                   \
  struct TopicOf<Type> {                        \
    static constexpr TopicId kId = TopicId::Id; \
  }
PETREL_COMMS_TOPIC(wisdom::WorldInfo, kWorldInfo);
PETREL_COMMS_TOPIC(wisdom::CommitmentMessage, kCommitment);
PETREL_COMMS_TOPIC(wisdom::RefereeCommand, kRefereeCommand);
PETREL_COMMS_TOPIC(wisdom::WheelVelocityCommand, kWheelVelocityCommand);
PETREL_COMMS_TOPIC(wisdom::KickerCommand, kKickerCommand);
PETREL_COMMS_TOPIC(wisdom::BallHandlerCommand, kBallHandlerCommand);
PETREL_COMMS_TOPIC(wisdom::OdometryReading, kOdometry);
PETREL_COMMS_TOPIC(wisdom::CameraFrame, kCameraFrame);
PETREL_COMMS_TOPIC(wisdom::CameraDetections, kCameraDetections);
PETREL_COMMS_TOPIC(SimClockTick, kSimClock);
PETREL_COMMS_TOPIC(GroundTruth, kGroundTruth);
PETREL_COMMS_TOPIC(wisdom::NetStateMessage, kNetState);
PETREL_COMMS_TOPIC(BallPlacement, kBallPlacement);
PETREL_COMMS_TOPIC(SimTickDone, kSimTickDone);
#undef PETREL_COMMS_TOPIC

/// Calls @p fn with a value-initialized sample of the plain type of @p topic
/// (`fn(wisdom::WorldInfo{})`, ...): the one switch from a topic to its type.
template <typename Fn>
decltype(auto) VisitTopicType(TopicId topic, Fn&& fn) {
  switch (topic) {
    case TopicId::kWorldInfo: return fn(wisdom::WorldInfo{});
    case TopicId::kCommitment: return fn(wisdom::CommitmentMessage{});
    case TopicId::kRefereeCommand: return fn(wisdom::RefereeCommand{});
    case TopicId::kWheelVelocityCommand: return fn(wisdom::WheelVelocityCommand{});
    case TopicId::kKickerCommand: return fn(wisdom::KickerCommand{});
    case TopicId::kBallHandlerCommand: return fn(wisdom::BallHandlerCommand{});
    case TopicId::kOdometry: return fn(wisdom::OdometryReading{});
    case TopicId::kCameraFrame: return fn(wisdom::CameraFrame{});
    case TopicId::kCameraDetections: return fn(wisdom::CameraDetections{});
    case TopicId::kSimClock: return fn(SimClockTick{});
    case TopicId::kGroundTruth: return fn(GroundTruth{});
    case TopicId::kNetState: return fn(wisdom::NetStateMessage{});
    case TopicId::kBallPlacement: return fn(BallPlacement{});
    case TopicId::kSimTickDone: return fn(SimTickDone{});
  }
  return fn(wisdom::WorldInfo{});
}

/// The partition name of @p scope for (team, robot), e.g. "petrel/team/cyan".
std::string PartitionFor(TopicScope scope, std::string_view team, int robot);

}  // namespace petrel::comms
