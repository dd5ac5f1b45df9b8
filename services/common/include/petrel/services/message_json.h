#pragma once
/// @file
/// JSON form of every bus message, for the command-line tools and recordings.
/// Times are integer nanoseconds (`stamp_ns`); enums are their names. Reading
/// JSON rejects unknown keys and wrongly typed values with an error naming the
/// key, so nothing a user writes is silently ignored.

#include <nlohmann/json.hpp>

#include "petrel/comms/sim_messages.h"
#include "petrel/comms/topics.h"
#include "petrel/wisdom/commitment_message.h"
#include "petrel/wisdom/device_messages.h"
#include "petrel/wisdom/net_state_message.h"
#include "petrel/wisdom/referee_command.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::wisdom {
void to_json(nlohmann::json& j, const Vec2& v);
void from_json(const nlohmann::json& j, Vec2& v);
void to_json(nlohmann::json& j, const Pose2D& v);
void from_json(const nlohmann::json& j, Pose2D& v);
void to_json(nlohmann::json& j, const BallEstimate& v);
void from_json(const nlohmann::json& j, BallEstimate& v);
void to_json(nlohmann::json& j, const Obstacle& v);
void from_json(const nlohmann::json& j, Obstacle& v);
void to_json(nlohmann::json& j, const PassOutlook& v);
void from_json(const nlohmann::json& j, PassOutlook& v);
void to_json(nlohmann::json& j, const WorldInfo& v);
void from_json(const nlohmann::json& j, WorldInfo& v);
void to_json(nlohmann::json& j, const CommitmentMessage& v);
void from_json(const nlohmann::json& j, CommitmentMessage& v);
void to_json(nlohmann::json& j, const RefereeCommand& v);
void from_json(const nlohmann::json& j, RefereeCommand& v);
void to_json(nlohmann::json& j, const WheelVelocityCommand& v);
void from_json(const nlohmann::json& j, WheelVelocityCommand& v);
void to_json(nlohmann::json& j, const KickerCommand& v);
void from_json(const nlohmann::json& j, KickerCommand& v);
void to_json(nlohmann::json& j, const BallHandlerCommand& v);
void from_json(const nlohmann::json& j, BallHandlerCommand& v);
void to_json(nlohmann::json& j, const OdometryReading& v);
void from_json(const nlohmann::json& j, OdometryReading& v);
void to_json(nlohmann::json& j, const CameraFrame& v);
void from_json(const nlohmann::json& j, CameraFrame& v);
void to_json(nlohmann::json& j, const Detection& v);
void from_json(const nlohmann::json& j, Detection& v);
void to_json(nlohmann::json& j, const CameraDetections& v);
void from_json(const nlohmann::json& j, CameraDetections& v);
void to_json(nlohmann::json& j, const MarkedPlace& v);
void from_json(const nlohmann::json& j, MarkedPlace& v);
void to_json(nlohmann::json& j, const RunningNetState& v);
void from_json(const nlohmann::json& j, RunningNetState& v);
void to_json(nlohmann::json& j, const NetStateMessage& v);
void from_json(const nlohmann::json& j, NetStateMessage& v);
}  // namespace petrel::wisdom

namespace petrel::comms {
void to_json(nlohmann::json& j, const SimClockTick& v);
void from_json(const nlohmann::json& j, SimClockTick& v);
void to_json(nlohmann::json& j, const BodyTruth& v);
void from_json(const nlohmann::json& j, BodyTruth& v);
void to_json(nlohmann::json& j, const BallTruth& v);
void from_json(const nlohmann::json& j, BallTruth& v);
void to_json(nlohmann::json& j, const SimTickDone& v);
void from_json(const nlohmann::json& j, SimTickDone& v);
void to_json(nlohmann::json& j, const BallPlacement& v);
void from_json(const nlohmann::json& j, BallPlacement& v);
void to_json(nlohmann::json& j, const GroundTruth& v);
void from_json(const nlohmann::json& j, GroundTruth& v);
}  // namespace petrel::comms

namespace petrel::services {

using comms::VisitTopicType;  // the one switch from a topic to its type (topics.h)

/// The JSON form of a sample of the Petrel topic @p dds_topic_name (e.g.
/// "petrel/WorldInfo"; a short name works too) from its CDR bytes, as a
/// recording keeps them. @throws std::invalid_argument for an unknown topic,
/// comms::CommsError for bytes that are not a sample of its type.
nlohmann::json SampleJsonFromCdr(std::string_view dds_topic_name, const std::uint8_t* cdr,
                                 std::size_t size);

}  // namespace petrel::services
