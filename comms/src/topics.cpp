#include "petrel/comms/topics.h"

#include <stdexcept>

namespace petrel::comms {

const std::array<TopicInfo, kNumTopics>& AllTopics() {
  static const std::array<TopicInfo, kNumTopics> kTopics = {{
      {TopicId::kWorldInfo, "petrel/WorldInfo", "world_info", TopicScope::kTeam},
      {TopicId::kCommitment, "petrel/Commitment", "commitment", TopicScope::kTeam},
      {TopicId::kRefereeCommand, "petrel/RefereeCommand", "referee", TopicScope::kReferee},
      {TopicId::kWheelVelocityCommand, "petrel/WheelVelocityCommand", "wheel_command",
       TopicScope::kDevices},
      {TopicId::kKickerCommand, "petrel/KickerCommand", "kicker_command", TopicScope::kDevices},
      {TopicId::kBallHandlerCommand, "petrel/BallHandlerCommand", "ball_handler_command",
       TopicScope::kDevices},
      {TopicId::kOdometry, "petrel/Odometry", "odometry", TopicScope::kDevices},
      {TopicId::kCameraFrame, "petrel/CameraFrame", "camera_frame", TopicScope::kDevices},
      {TopicId::kCameraDetections, "petrel/CameraDetections", "camera_detections",
       TopicScope::kDevices},
      {TopicId::kSimClock, "petrel/SimClock", "sim_clock", TopicScope::kSim},
      {TopicId::kGroundTruth, "petrel/GroundTruth", "ground_truth", TopicScope::kSim},
      {TopicId::kNetState, "petrel/NetState", "net_state", TopicScope::kTeam},
      {TopicId::kBallPlacement, "petrel/BallPlacement", "ball_placement", TopicScope::kSim},
      {TopicId::kSimTickDone, "petrel/SimTickDone", "sim_tick_done", TopicScope::kDevices},
  }};
  return kTopics;
}

const TopicInfo& GetTopicInfo(TopicId id) {
  return AllTopics().at(static_cast<std::size_t>(id));
}

const TopicInfo& FindTopic(std::string_view name) {
  for (const TopicInfo& t : AllTopics()) {
    if (name == t.short_name || name == t.name) return t;
  }
  std::string known;
  for (const TopicInfo& t : AllTopics()) {
    if (!known.empty()) known += ", ";
    known += t.short_name;
  }
  throw std::invalid_argument("unknown topic '" + std::string(name) +
                              "' (expected one of: " + known + ")");
}

std::string PartitionFor(TopicScope scope, std::string_view team, int robot) {
  switch (scope) {
    case TopicScope::kTeam: return "petrel/team/" + std::string(team);
    case TopicScope::kReferee: return "petrel/referee";
    case TopicScope::kDevices:
      return "petrel/robot/" + std::string(team) + "/" + std::to_string(robot);
    case TopicScope::kSim: return "petrel/sim";
  }
  return "petrel";
}

}  // namespace petrel::comms
