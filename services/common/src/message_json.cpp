#include "petrel/services/message_json.h"

#include <cstdlib>
#include <set>
#include <stdexcept>
#include <string>

#include "petrel/comms/recording.h"

namespace petrel::services::internal {

using nlohmann::json;

// Reads the keys of one JSON object strictly: every key must be known, every
// value of the right type; missing keys keep their defaults.
class StrictObject {
 public:
  StrictObject(const json& j, const char* type) : j_(j), type_(type) {
    if (!j.is_object()) {
      throw std::invalid_argument(type_ + ": expected a JSON object, got " + j.dump());
    }
  }
  template <typename T>
  StrictObject& Get(const char* key, T* out) {
    known_.insert(key);
    const auto it = j_.find(key);
    if (it == j_.end()) return *this;
    try {
      *out = it->get<T>();
    } catch (const std::exception& e) {
      throw std::invalid_argument(type_ + "." + key + ": " + e.what());
    }
    return *this;
  }
  StrictObject& GetNanos(const char* key, std::chrono::nanoseconds* out) {
    std::int64_t ns = out->count();
    Get(key, &ns);
    *out = std::chrono::nanoseconds(ns);
    return *this;
  }
  // Reads an enum written as its name, e.g. "REQUEST".
  template <typename E, typename NameFn>
  StrictObject& GetEnum(const char* key, E* out, int count, NameFn name_of) {
    known_.insert(key);
    const auto it = j_.find(key);
    if (it == j_.end()) return *this;
    if (!it->is_string()) {
      throw std::invalid_argument(type_ + "." + key + ": expected a name string");
    }
    const std::string text = it->get<std::string>();
    std::string names;
    for (int i = 0; i < count; ++i) {
      const E e = static_cast<E>(i);
      if (text == name_of(e)) {
        *out = e;
        return *this;
      }
      names += (i ? ", " : "") + std::string(name_of(e));
    }
    throw std::invalid_argument(type_ + "." + key + ": unknown value '" + text +
                                "' (expected one of: " + names + ")");
  }
  // Throws if the object has a key that no Get asked for.
  void Done() const {
    for (const auto& item : j_.items()) {
      if (known_.count(item.key()) == 0) {
        std::string names;
        for (const auto& k : known_) names += (names.empty() ? "" : ", ") + k;
        throw std::invalid_argument(type_ + ": unknown key '" + item.key() +
                                    "' (expected one of: " + names + ")");
      }
    }
  }

 private:
  const json& j_;
  std::string type_;
  std::set<std::string> known_;
};

const char* DetectionKindName(wisdom::DetectionKind k) {
  switch (k) {
    case wisdom::DetectionKind::kBall: return "BALL";
    case wisdom::DetectionKind::kObstacle: return "OBSTACLE";
    case wisdom::DetectionKind::kGoalPost: return "GOAL_POST";
    case wisdom::DetectionKind::kLinePoint: return "LINE_POINT";
  }
  return "?";
}

}  // namespace petrel::services::internal

using nlohmann::json;
using petrel::services::internal::StrictObject;

namespace petrel::wisdom {

void to_json(json& j, const Vec2& v) {
  j = json::array({v.x, v.y});
}
void from_json(const json& j, Vec2& v) {
  if (!j.is_array() || j.size() != 2) {
    throw std::invalid_argument("expected [x, y], got " + j.dump());
  }
  v = {j[0].get<double>(), j[1].get<double>()};
}
void to_json(json& j, const Pose2D& v) {
  j = json::array({v.x, v.y, v.theta});
}
void from_json(const json& j, Pose2D& v) {
  if (!j.is_array() || j.size() != 3) {
    throw std::invalid_argument("expected [x, y, theta], got " + j.dump());
  }
  v = {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

void to_json(json& j, const BallEstimate& v) {
  j = {{"visible", v.visible},
       {"position", v.position},
       {"velocity", v.velocity},
       {"confidence", v.confidence},
       {"age_ns", v.age.count()}};
}
void from_json(const json& j, BallEstimate& v) {
  StrictObject(j, "BallEstimate")
      .Get("visible", &v.visible)
      .Get("position", &v.position)
      .Get("velocity", &v.velocity)
      .Get("confidence", &v.confidence)
      .GetNanos("age_ns", &v.age)
      .Done();
}

void to_json(json& j, const Obstacle& v) {
  j = {{"position", v.position},
       {"velocity", v.velocity},
       {"radius", v.radius},
       {"confidence", v.confidence}};
}
void from_json(const json& j, Obstacle& v) {
  StrictObject(j, "Obstacle")
      .Get("position", &v.position)
      .Get("velocity", &v.velocity)
      .Get("radius", &v.radius)
      .Get("confidence", &v.confidence)
      .Done();
}

void to_json(json& j, const PassOutlook& v) {
  j = {{"valid", v.valid},
       {"choice", RelationalBehaviorName(v.choice)},
       {"policy", PassChoicePolicyName(v.policy)},
       {"p_short", v.p_short},
       {"p_long", v.p_long},
       {"taker_cell", PassCellName(v.taker_cell)},
       {"receiver_cell", PassCellName(v.receiver_cell)},
       {"receiver", v.receiver},
       {"at_ns", v.at.count()}};
}
void from_json(const json& j, PassOutlook& v) {
  std::string taker = PassCellName(v.taker_cell), receiver = PassCellName(v.receiver_cell);
  StrictObject(j, "PassOutlook")
      .Get("valid", &v.valid)
      .GetEnum("choice", &v.choice, 4, RelationalBehaviorName)
      .GetEnum("policy", &v.policy, 3, PassChoicePolicyName)
      .Get("p_short", &v.p_short)
      .Get("p_long", &v.p_long)
      .Get("taker_cell", &taker)
      .Get("receiver_cell", &receiver)
      .Get("receiver", &v.receiver)
      .GetNanos("at_ns", &v.at)
      .Done();
  const auto cell = [](const std::string& name, const char* key) {
    if (const auto c = ParsePassCell(name)) return *c;
    throw std::invalid_argument(std::string("PassOutlook.") + key + ": unknown square '" + name +
                                "' (expected X1Y1, X2Y1, X1Y2, X2Y2, X1Y3, X2Y3 or none)");
  };
  v.taker_cell = cell(taker, "taker_cell");
  v.receiver_cell = cell(receiver, "receiver_cell");
}

void to_json(json& j, const WorldInfo& v) {
  // Known flags by name, flags beyond them as "bit<N>": no raised flag is lost.
  json flags = json::array();
  for (int i = 0; i < 32; ++i) {
    if (((v.sync.bits() >> i) & 1u) == 0) continue;
    if (i < kNumSyncFlags) {
      flags.push_back(SyncFlagName(static_cast<SyncFlag>(i)));
    } else {
      flags.push_back("bit" + std::to_string(i));
    }
  }
  j = {{"team", v.team},
       {"robot", v.robot},
       {"sequence", v.sequence},
       {"stamp_ns", v.stamp.count()},
       {"pose", v.pose},
       {"pose_covariance", v.pose_covariance},
       {"velocity", v.velocity},
       {"angular_velocity", v.angular_velocity},
       {"target_pose", v.target_pose},
       {"battery_level", v.battery_level},
       {"motors_on", v.motors_on},
       {"running", v.running},
       {"kicker_operational", v.kicker_operational},
       {"has_ball", v.has_ball},
       {"is_goalkeeper", v.is_goalkeeper},
       {"ball", v.ball},
       {"obstacles", v.obstacles},
       {"role", v.role},
       {"behavior", v.behavior},
       {"sync", flags},
       {"custom_flags", v.custom_flags},
       {"pass_outlook", v.pass_outlook}};
}
void from_json(const json& j, WorldInfo& v) {
  std::vector<std::string> flags;
  StrictObject(j, "WorldInfo")
      .Get("team", &v.team)
      .Get("robot", &v.robot)
      .Get("sequence", &v.sequence)
      .GetNanos("stamp_ns", &v.stamp)
      .Get("pose", &v.pose)
      .Get("pose_covariance", &v.pose_covariance)
      .Get("velocity", &v.velocity)
      .Get("angular_velocity", &v.angular_velocity)
      .Get("target_pose", &v.target_pose)
      .Get("battery_level", &v.battery_level)
      .Get("motors_on", &v.motors_on)
      .Get("running", &v.running)
      .Get("kicker_operational", &v.kicker_operational)
      .Get("has_ball", &v.has_ball)
      .Get("is_goalkeeper", &v.is_goalkeeper)
      .Get("ball", &v.ball)
      .Get("obstacles", &v.obstacles)
      .Get("role", &v.role)
      .Get("behavior", &v.behavior)
      .Get("sync", &flags)
      .Get("custom_flags", &v.custom_flags)
      .Get("pass_outlook", &v.pass_outlook)
      .Done();
  std::uint32_t bits = 0;
  for (const std::string& name : flags) {
    bool found = false;
    if (name.rfind("bit", 0) == 0 && name.size() > 3) {
      const int bit = std::atoi(name.c_str() + 3);
      if (bit >= kNumSyncFlags && bit < 32 && name == "bit" + std::to_string(bit)) {
        bits |= 1u << bit;
        continue;
      }
    }
    for (int i = 0; i < kNumSyncFlags && !found; ++i) {
      const auto f = static_cast<SyncFlag>(i);
      if (name == SyncFlagName(f)) {
        bits |= 1u << i;
        found = true;
      }
    }
    if (!found) {
      throw std::invalid_argument("WorldInfo.sync: unknown flag '" + name +
                                  "' (expected a flag name or bit<N>, N in " +
                                  std::to_string(kNumSyncFlags) + "..31)");
    }
  }
  v.sync = SyncFlags(bits);
}

void to_json(json& j, const CommitmentMessage& v) {
  j = {{"team", v.team},
       {"sender", v.sender},
       {"addressee", v.addressee},
       {"kind", CommitmentKindName(v.kind)},
       {"behavior", RelationalBehaviorName(v.behavior)},
       {"custom_behavior", v.custom_behavior},
       {"attempt", v.attempt},
       {"requester", v.requester},
       {"partner_rank", v.partner_rank},
       {"sequence", v.sequence},
       {"stamp_ns", v.stamp.count()}};
}
void from_json(const json& j, CommitmentMessage& v) {
  StrictObject(j, "CommitmentMessage")
      .Get("team", &v.team)
      .Get("sender", &v.sender)
      .Get("addressee", &v.addressee)
      .GetEnum("kind", &v.kind, 6, CommitmentKindName)
      .GetEnum("behavior", &v.behavior, 4, RelationalBehaviorName)
      .Get("custom_behavior", &v.custom_behavior)
      .Get("attempt", &v.attempt)
      .Get("requester", &v.requester)
      .Get("partner_rank", &v.partner_rank)
      .Get("sequence", &v.sequence)
      .GetNanos("stamp_ns", &v.stamp)
      .Done();
}

void to_json(json& j, const RefereeCommand& v) {
  j = {{"command", RefereeCommandName(v.command)},
       {"target_team", v.target_team},
       {"robot", v.robot},
       {"sequence", v.sequence},
       {"stamp_ns", v.stamp.count()}};
}
void from_json(const json& j, RefereeCommand& v) {
  StrictObject(j, "RefereeCommand")
      .GetEnum("command", &v.command, kNumRefereeCommands, RefereeCommandName)
      .Get("target_team", &v.target_team)
      .Get("robot", &v.robot)
      .Get("sequence", &v.sequence)
      .GetNanos("stamp_ns", &v.stamp)
      .Done();
}

void to_json(json& j, const WheelVelocityCommand& v) {
  j = {{"sequence", v.sequence}, {"stamp_ns", v.stamp.count()}, {"wheel_rad_s", v.wheel_rad_s}};
}
void from_json(const json& j, WheelVelocityCommand& v) {
  StrictObject(j, "WheelVelocityCommand")
      .Get("sequence", &v.sequence)
      .GetNanos("stamp_ns", &v.stamp)
      .Get("wheel_rad_s", &v.wheel_rad_s)
      .Done();
}

void to_json(json& j, const KickerCommand& v) {
  j = {{"sequence", v.sequence},
       {"stamp_ns", v.stamp.count()},
       {"strength", v.strength},
       {"lob_angle_rad", v.lob_angle_rad}};
}
void from_json(const json& j, KickerCommand& v) {
  StrictObject(j, "KickerCommand")
      .Get("sequence", &v.sequence)
      .GetNanos("stamp_ns", &v.stamp)
      .Get("strength", &v.strength)
      .Get("lob_angle_rad", &v.lob_angle_rad)
      .Done();
}

void to_json(json& j, const BallHandlerCommand& v) {
  j = {{"sequence", v.sequence},
       {"stamp_ns", v.stamp.count()},
       {"engaged", v.engaged},
       {"drum_rad_s", v.drum_rad_s}};
}
void from_json(const json& j, BallHandlerCommand& v) {
  StrictObject(j, "BallHandlerCommand")
      .Get("sequence", &v.sequence)
      .GetNanos("stamp_ns", &v.stamp)
      .Get("engaged", &v.engaged)
      .Get("drum_rad_s", &v.drum_rad_s)
      .Done();
}

void to_json(json& j, const OdometryReading& v) {
  j = {{"sequence", v.sequence},
       {"stamp_ns", v.stamp.count()},
       {"ticks", v.ticks},
       {"gyro_rad_s", v.gyro_rad_s},
       {"battery_percent", v.battery_percent}};
}
void from_json(const json& j, OdometryReading& v) {
  StrictObject(j, "OdometryReading")
      .Get("sequence", &v.sequence)
      .GetNanos("stamp_ns", &v.stamp)
      .Get("ticks", &v.ticks)
      .Get("gyro_rad_s", &v.gyro_rad_s)
      .Get("battery_percent", &v.battery_percent)
      .Done();
}

void to_json(json& j, const CameraFrame& v) {
  // Pixels are summarized, not dumped: a frame is hundreds of kilobytes.
  std::uint64_t sum = 0;
  for (const std::uint8_t b : v.data) sum += b;
  j = {{"sequence", v.sequence}, {"stamp_ns", v.stamp.count()}, {"width", v.width},
       {"height", v.height},     {"encoding", v.encoding},      {"bytes", v.data.size()},
       {"byte_sum", sum}};
}
void from_json(const json& j, CameraFrame& v) {
  std::uint8_t fill = 0;
  StrictObject(j, "CameraFrame")
      .Get("sequence", &v.sequence)
      .GetNanos("stamp_ns", &v.stamp)
      .Get("width", &v.width)
      .Get("height", &v.height)
      .Get("encoding", &v.encoding)
      .Get("fill", &fill)
      .Done();
  const std::size_t channels = v.encoding == "mono8" ? 1 : 3;
  v.data.assign(static_cast<std::size_t>(v.width) * static_cast<std::size_t>(v.height) * channels,
                fill);
}

void to_json(json& j, const Detection& v) {
  j = {{"kind", services::internal::DetectionKindName(v.kind)},
       {"range_m", v.range_m},
       {"bearing_rad", v.bearing_rad},
       {"confidence", v.confidence}};
}
void from_json(const json& j, Detection& v) {
  StrictObject(j, "Detection")
      .GetEnum("kind", &v.kind, 4, services::internal::DetectionKindName)
      .Get("range_m", &v.range_m)
      .Get("bearing_rad", &v.bearing_rad)
      .Get("confidence", &v.confidence)
      .Done();
}

void to_json(json& j, const CameraDetections& v) {
  j = {{"sequence", v.sequence}, {"stamp_ns", v.stamp.count()}, {"detections", v.detections}};
}
void from_json(const json& j, CameraDetections& v) {
  StrictObject(j, "CameraDetections")
      .Get("sequence", &v.sequence)
      .GetNanos("stamp_ns", &v.stamp)
      .Get("detections", &v.detections)
      .Done();
}

void to_json(json& j, const MarkedPlace& v) {
  j = {{"place", v.place}, {"tokens", v.tokens}};
}
void from_json(const json& j, MarkedPlace& v) {
  StrictObject(j, "MarkedPlace").Get("place", &v.place).Get("tokens", &v.tokens).Done();
}

void to_json(json& j, const RunningNetState& v) {
  j = {{"path", v.path},     {"net", v.net},
       {"marked", v.marked}, {"marked_dropped", v.marked_dropped},
       {"fired", v.fired},   {"fired_dropped", v.fired_dropped}};
}
void from_json(const json& j, RunningNetState& v) {
  StrictObject(j, "RunningNetState")
      .Get("path", &v.path)
      .Get("net", &v.net)
      .Get("marked", &v.marked)
      .Get("marked_dropped", &v.marked_dropped)
      .Get("fired", &v.fired)
      .Get("fired_dropped", &v.fired_dropped)
      .Done();
}

void to_json(json& j, const NetStateMessage& v) {
  j = {{"team", v.team},
       {"robot", v.robot},
       {"sequence_number", v.sequence_number},
       {"stamp_ns", v.stamp.count()},
       {"tick", v.tick},
       {"nets", v.nets}};
}
void from_json(const json& j, NetStateMessage& v) {
  StrictObject(j, "NetState")
      .Get("team", &v.team)
      .Get("robot", &v.robot)
      .Get("sequence_number", &v.sequence_number)
      .GetNanos("stamp_ns", &v.stamp)
      .Get("tick", &v.tick)
      .Get("nets", &v.nets)
      .Done();
}

}  // namespace petrel::wisdom

namespace petrel::comms {

void to_json(json& j, const SimClockTick& v) {
  j = {{"step", v.step},
       {"sim_time_ns", v.sim_time.count()},
       {"real_time_factor", v.real_time_factor},
       {"paused", v.paused}};
}
void from_json(const json& j, SimClockTick& v) {
  StrictObject(j, "SimClockTick")
      .Get("step", &v.step)
      .GetNanos("sim_time_ns", &v.sim_time)
      .Get("real_time_factor", &v.real_time_factor)
      .Get("paused", &v.paused)
      .Done();
}

void to_json(json& j, const BodyTruth& v) {
  j = {{"team", v.team},
       {"robot", v.robot},
       {"pose", v.pose},
       {"velocity", v.velocity},
       {"angular_velocity", v.angular_velocity}};
}
void from_json(const json& j, BodyTruth& v) {
  StrictObject(j, "BodyTruth")
      .Get("team", &v.team)
      .Get("robot", &v.robot)
      .Get("pose", &v.pose)
      .Get("velocity", &v.velocity)
      .Get("angular_velocity", &v.angular_velocity)
      .Done();
}

void to_json(json& j, const BallTruth& v) {
  j = {{"position", v.position},
       {"velocity", v.velocity},
       {"held_by_team", v.held_by_team},
       {"held_by_robot", v.held_by_robot}};
}
void from_json(const json& j, BallTruth& v) {
  StrictObject(j, "BallTruth")
      .Get("position", &v.position)
      .Get("velocity", &v.velocity)
      .Get("held_by_team", &v.held_by_team)
      .Get("held_by_robot", &v.held_by_robot)
      .Done();
}

void to_json(json& j, const SimTickDone& v) {
  j = {{"sim_time_ns", v.sim_time.count()}, {"ticks", v.ticks}};
}
void from_json(const json& j, SimTickDone& v) {
  StrictObject(j, "SimTickDone").GetNanos("sim_time_ns", &v.sim_time).Get("ticks", &v.ticks).Done();
}

void to_json(json& j, const BallPlacement& v) {
  j = {{"sequence_number", v.sequence_number},
       {"stamp_ns", v.stamp.count()},
       {"position", v.position}};
}
void from_json(const json& j, BallPlacement& v) {
  StrictObject(j, "BallPlacement")
      .Get("sequence_number", &v.sequence_number)
      .GetNanos("stamp_ns", &v.stamp)
      .Get("position", &v.position)
      .Done();
}

void to_json(json& j, const GroundTruth& v) {
  j = {{"step", v.step},
       {"sim_time_ns", v.sim_time.count()},
       {"robots", v.robots},
       {"ball", v.ball}};
}
void from_json(const json& j, GroundTruth& v) {
  StrictObject(j, "GroundTruth")
      .Get("step", &v.step)
      .GetNanos("sim_time_ns", &v.sim_time)
      .Get("robots", &v.robots)
      .Get("ball", &v.ball)
      .Done();
}

}  // namespace petrel::comms

namespace petrel::services {

nlohmann::json SampleJsonFromCdr(std::string_view dds_topic_name, const std::uint8_t* cdr,
                                 std::size_t size) {
  return VisitTopicType(comms::FindTopic(dds_topic_name).id, [&](auto sample) {
    using T = decltype(sample);
    return nlohmann::json(comms::DecodeCdr<T>(cdr, size));
  });
}

}  // namespace petrel::services
