#include "conversions.h"

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "petrel/comms/errors.h"

namespace petrel::comms::internal {
namespace {

// Throws CommsError naming @p field when @p in has more than @p bound characters.
void CheckLength(const std::string& in, std::size_t bound, const char* field) {
  if (in.size() > bound) {
    throw CommsError(std::string(field) + " '" + in + "' is " + std::to_string(in.size()) +
                     " characters; at most " + std::to_string(bound) + " fit on the wire");
  }
}

template <std::size_t N>
void PutString(const std::string& in, eprosima::fastrtps::fixed_string<N>* out, const char* field) {
  CheckLength(in, N, field);
  *out = in;
}
// An unbounded IDL string that carries at most @p bound characters (the
// sequences of names: see idl/NetState.idl's `fired`).
void PutString(const std::string& in, std::size_t bound, std::string* out, const char* field) {
  CheckLength(in, bound, field);
  *out = in;
}

template <typename Vector>
void CheckBound(const Vector& v, std::size_t bound, const char* field) {
  if (v.size() > bound) {
    throw CommsError(std::string(field) + " has " + std::to_string(v.size()) +
                     " elements; at most " + std::to_string(bound) + " fit on the wire");
  }
}

std::uint16_t PutRobot(int robot, const char* field) {
  if (robot < 0 || robot > 0xFFFF) {
    throw CommsError(std::string(field) + " " + std::to_string(robot) + " is outside 0..65535");
  }
  return static_cast<std::uint16_t>(robot);
}

idl::Vector2 ToIdl(const wisdom::Vec2& v) {
  idl::Vector2 out;
  out.x(v.x);
  out.y(v.y);
  return out;
}
wisdom::Vec2 FromIdl(const idl::Vector2& v) {
  return {v.x(), v.y()};
}

idl::Pose2D ToIdl(const wisdom::Pose2D& p) {
  idl::Pose2D out;
  out.x(p.x);
  out.y(p.y);
  out.theta(p.theta);
  return out;
}
wisdom::Pose2D FromIdl(const idl::Pose2D& p) {
  return {p.x(), p.y(), p.theta()};
}

// Checks a received sample field by field and keeps the first flaw. Field
// names carry "[]" for sequence elements; the indices passed fill them in
// (only when a flaw is written: the good path does not format strings).
class Checker {
 public:
  explicit Checker(const ReceiveLimits& limits) : limits_(limits) {}

  bool Finite(double v, const char* field, std::size_t i = 0, std::size_t k = 0) {
    if (std::isfinite(v)) return true;
    return Fail(field, i, k, Text(v), "a finite number");
  }
  bool Finite(const idl::Vector2& v, const char* field, std::size_t i = 0) {
    return Finite(v.x(), field, i) && Finite(v.y(), field, i);
  }
  bool Finite(const idl::Pose2D& p, const char* field, std::size_t i = 0) {
    return Finite(p.x(), field, i) && Finite(p.y(), field, i) && Finite(p.theta(), field, i);
  }
  template <std::size_t N>
  bool Finite(const std::array<double, N>& a, const char* field) {
    for (double v : a) {
      if (!Finite(v, field)) return false;
    }
    return true;
  }
  bool InRange(double v, double lo, double hi, const char* field) {
    if (v >= lo && v <= hi) return true;
    return Fail(field, 0, 0, Text(v), "in [" + Text(lo) + ", " + Text(hi) + "]");
  }
  // An enum's value is 0..last (fastddsgen enums are 32-bit on the wire).
  template <typename Enum>
  bool InEnum(Enum v, Enum last, const char* field, std::size_t i = 0) {
    const auto raw = static_cast<std::uint32_t>(v);
    if (raw <= static_cast<std::uint32_t>(last)) return true;
    return Fail(field, i, 0, std::to_string(raw),
                "0.." + std::to_string(static_cast<std::uint32_t>(last)));
  }
  bool Bound(std::size_t size, std::size_t bound, const char* field, std::size_t i = 0) {
    if (size <= bound) return true;
    return Fail(field, i, 0, std::to_string(size) + " elements",
                "at most " + std::to_string(bound));
  }
  // A name received as an unbounded string: at most @p bound characters and
  // no NUL inside (what a bounded string's generated code would truncate).
  bool NameWithin(const std::string& name, std::size_t bound, const char* field, std::size_t i = 0,
                  std::size_t k = 0) {
    if (name.size() <= bound && name.find('\0') == std::string::npos) return true;
    return Fail(field, i, k,
                std::to_string(name.size()) + " characters" +
                    (name.find('\0') == std::string::npos ? "" : " with a NUL inside"),
                "at most " + std::to_string(bound) + " characters, no NUL");
  }
  // A robot number of any team (-1 allowed when @p none_ok).
  bool Robot(int robot, const char* field, bool none_ok = false, std::size_t i = 0) {
    if (robot <= kMaxRobot && robot >= (none_ok ? -1 : 0)) return true;
    return Fail(field, i, 0, std::to_string(robot), none_ok ? "-1..255" : "0..255");
  }
  // A robot number of @p team: within the receiver's team when it is that team.
  bool TeamRobot(const std::string& team, int robot, const char* field, bool broadcast_ok = false) {
    if (broadcast_ok && robot == wisdom::kBroadcast) return true;
    if (!Robot(robot, field)) return false;
    if (limits_.team_size <= 0 || limits_.team.empty() || team != limits_.team) return true;
    if (robot < limits_.team_size) return true;
    return Fail(field, 0, 0, std::to_string(robot),
                "a robot of team " + limits_.team + ", 0.." +
                    std::to_string(limits_.team_size - 1) +
                    (broadcast_ok ? " or " + std::to_string(wisdom::kBroadcast) : ""));
  }
  bool Stamp(std::int64_t stamp_ns, const char* field) {
    if (stamp_ns <= limits_.latest_stamp.count()) return true;
    return Fail(field, 0, 0, std::to_string(stamp_ns),
                "at most " + std::to_string(limits_.latest_stamp.count()) +
                    " (the receiver's clock plus the lead it allows)");
  }
  bool Fail(const char* field, std::size_t i, std::size_t k, std::string value,
            std::string expected) {
    if (!flaw_) flaw_ = Flaw{Name(field, i, k), std::move(value), std::move(expected)};
    return false;
  }
  std::optional<Flaw> Result() { return std::move(flaw_); }

 private:
  static std::string Text(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  }
  static std::string Name(const char* field, std::size_t i, std::size_t k) {
    std::string name = field;
    for (std::size_t index : {i, k}) {
      const auto at = name.find("[]");
      if (at == std::string::npos) break;
      name.replace(at, 2, "[" + std::to_string(index) + "]");
    }
    return name;
  }

  const ReceiveLimits& limits_;
  std::optional<Flaw> flaw_;
};

}  // namespace

std::optional<Flaw>& LastWireFlaw() {
  thread_local std::optional<Flaw> flaw;
  return flaw;
}

//-------------------------------- team topics --------------------------------

void ToIdl(const wisdom::WorldInfo& in, idl::WorldInfo* out) {
  PutString(in.team, &out->team(), "WorldInfo.team");
  if (in.robot < 0 || in.robot > 255) {
    throw CommsError("WorldInfo.robot " + std::to_string(in.robot) + " is outside 0..255");
  }
  out->robot(static_cast<std::uint16_t>(in.robot));
  out->sequence_number(in.sequence);
  out->stamp_ns(in.stamp.count());
  out->pose(ToIdl(in.pose));
  out->pose_covariance(in.pose_covariance);
  out->velocity(ToIdl(in.velocity));
  out->angular_velocity(in.angular_velocity);
  out->target_pose(ToIdl(in.target_pose));
  out->battery_level(in.battery_level);
  out->motors_on(in.motors_on);
  out->running(in.running);
  out->kicker_operational(in.kicker_operational);
  out->has_ball(in.has_ball);
  out->is_goalkeeper(in.is_goalkeeper);
  idl::BallEstimate& ball = out->ball();
  ball.visible(in.ball.visible);
  ball.position(ToIdl(in.ball.position));
  ball.velocity(ToIdl(in.ball.velocity));
  ball.confidence(in.ball.confidence);
  ball.age_ns(in.ball.age.count());
  CheckBound(in.obstacles, wisdom::kMaxObstacles, "WorldInfo.obstacles");
  out->obstacles().resize(in.obstacles.size());
  for (std::size_t i = 0; i < in.obstacles.size(); ++i) {
    idl::Obstacle& o = out->obstacles()[i];
    o.position(ToIdl(in.obstacles[i].position));
    o.velocity(ToIdl(in.obstacles[i].velocity));
    o.radius(in.obstacles[i].radius);
    o.confidence(in.obstacles[i].confidence);
  }
  PutString(in.role, &out->role(), "WorldInfo.role");
  PutString(in.behavior, &out->behavior(), "WorldInfo.behavior");
  out->sync_flags(in.sync.bits());
  CheckBound(in.custom_flags, wisdom::kMaxCustomFlags, "WorldInfo.custom_flags");
  out->custom_flags().resize(in.custom_flags.size());
  for (std::size_t i = 0; i < in.custom_flags.size(); ++i) {
    PutString(in.custom_flags[i], wisdom::kMaxNameLength, &out->custom_flags()[i],
              "WorldInfo.custom_flags[]");
  }
  const wisdom::PassOutlook& po = in.pass_outlook;
  idl::PassOutlook& o = out->pass_outlook();
  o.valid(po.valid);
  o.choice(static_cast<std::uint8_t>(po.choice));
  o.policy(static_cast<std::uint8_t>(po.policy));
  o.p_short(po.p_short);
  o.p_long(po.p_long);
  o.taker_cell(static_cast<std::int16_t>(po.taker_cell));
  o.receiver_cell(static_cast<std::int16_t>(po.receiver_cell));
  o.receiver(static_cast<std::int16_t>(po.receiver));
  o.at_ns(po.at.count());
}

std::optional<Flaw> FromIdl(const idl::WorldInfo& in, const ReceiveLimits& limits,
                            wisdom::WorldInfo* out) {
  Checker c(limits);
  out->team = in.team().to_string();
  if (!c.TeamRobot(out->team, in.robot(), "WorldInfo.robot") ||
      !c.Stamp(in.stamp_ns(), "WorldInfo.stamp_ns") || !c.Finite(in.pose(), "WorldInfo.pose") ||
      !c.Finite(in.pose_covariance(), "WorldInfo.pose_covariance") ||
      !c.Finite(in.velocity(), "WorldInfo.velocity") ||
      !c.Finite(in.angular_velocity(), "WorldInfo.angular_velocity") ||
      !c.Finite(in.target_pose(), "WorldInfo.target_pose") ||
      !c.Finite(in.battery_level(), "WorldInfo.battery_level") ||
      !c.Finite(in.ball().position(), "WorldInfo.ball.position") ||
      !c.Finite(in.ball().velocity(), "WorldInfo.ball.velocity") ||
      !c.Finite(in.ball().confidence(), "WorldInfo.ball.confidence") ||
      !c.Bound(in.obstacles().size(), wisdom::kMaxObstacles, "WorldInfo.obstacles") ||
      !c.Bound(in.custom_flags().size(), wisdom::kMaxCustomFlags, "WorldInfo.custom_flags")) {
    return c.Result();
  }
  for (std::size_t i = 0; i < in.custom_flags().size(); ++i) {
    if (!c.NameWithin(in.custom_flags()[i], wisdom::kMaxNameLength, "WorldInfo.custom_flags[]",
                      i)) {
      return c.Result();
    }
  }
  const idl::PassOutlook& po = in.pass_outlook();
  const auto odds = [&](double p, const char* field) {
    return p == -1.0 || c.InRange(p, 0.0, 1.0, field);
  };
  const auto cell = [&](std::int16_t v, bool none_ok, const char* field) {
    if ((v >= 0 && v < wisdom::kPassCells) || (none_ok && v == -1)) return true;
    return c.Fail(field, 0, 0, std::to_string(v), none_ok ? "-1..5" : "0..5");
  };
  const auto choice = [&](std::uint8_t v) {
    if (v == static_cast<std::uint8_t>(wisdom::RelationalBehavior::kShortPass) ||
        v == static_cast<std::uint8_t>(wisdom::RelationalBehavior::kLongPass)) {
      return true;
    }
    return c.Fail("WorldInfo.pass_outlook.choice", 0, 0, std::to_string(v),
                  "1 (short pass) or 2 (long pass)");
  };
  if (po.valid() &&
      (!choice(po.choice()) || !c.InRange(po.policy(), 0, 2, "WorldInfo.pass_outlook.policy") ||
       !odds(po.p_short(), "WorldInfo.pass_outlook.p_short") ||
       !odds(po.p_long(), "WorldInfo.pass_outlook.p_long") ||
       !cell(po.taker_cell(), false, "WorldInfo.pass_outlook.taker_cell") ||
       !cell(po.receiver_cell(), true, "WorldInfo.pass_outlook.receiver_cell") ||
       !c.Robot(po.receiver(), "WorldInfo.pass_outlook.receiver", true) ||
       !c.Stamp(po.at_ns(), "WorldInfo.pass_outlook.at_ns"))) {
    return c.Result();
  }
  for (std::size_t i = 0; i < in.obstacles().size(); ++i) {
    const idl::Obstacle& o = in.obstacles()[i];
    if (!c.Finite(o.position(), "WorldInfo.obstacles[].position", i) ||
        !c.Finite(o.velocity(), "WorldInfo.obstacles[].velocity", i) ||
        !c.Finite(o.radius(), "WorldInfo.obstacles[].radius", i) ||
        !c.Finite(o.confidence(), "WorldInfo.obstacles[].confidence", i)) {
      return c.Result();
    }
  }
  out->robot = in.robot();
  out->sequence = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  out->pose = FromIdl(in.pose());
  out->pose_covariance = in.pose_covariance();
  out->velocity = FromIdl(in.velocity());
  out->angular_velocity = in.angular_velocity();
  out->target_pose = FromIdl(in.target_pose());
  out->battery_level = in.battery_level();
  out->motors_on = in.motors_on();
  out->running = in.running();
  out->kicker_operational = in.kicker_operational();
  out->has_ball = in.has_ball();
  out->is_goalkeeper = in.is_goalkeeper();
  out->ball.visible = in.ball().visible();
  out->ball.position = FromIdl(in.ball().position());
  out->ball.velocity = FromIdl(in.ball().velocity());
  out->ball.confidence = in.ball().confidence();
  out->ball.age = wisdom::Duration(in.ball().age_ns());
  out->obstacles.resize(in.obstacles().size());
  for (std::size_t i = 0; i < in.obstacles().size(); ++i) {
    const idl::Obstacle& o = in.obstacles()[i];
    out->obstacles[i] = {FromIdl(o.position()), FromIdl(o.velocity()), o.radius(), o.confidence()};
  }
  out->role = in.role().to_string();
  out->behavior = in.behavior().to_string();
  out->sync = wisdom::SyncFlags(in.sync_flags());
  out->custom_flags = in.custom_flags();
  out->pass_outlook = wisdom::PassOutlook{};
  if (po.valid()) {
    wisdom::PassOutlook& o = out->pass_outlook;
    o.valid = true;
    o.choice = static_cast<wisdom::RelationalBehavior>(po.choice());
    o.policy = static_cast<wisdom::PassChoicePolicy>(po.policy());
    o.p_short = po.p_short();
    o.p_long = po.p_long();
    o.taker_cell = po.taker_cell();
    o.receiver_cell = po.receiver_cell();
    o.receiver = po.receiver();
    o.at = wisdom::Time(po.at_ns());
  }
  return std::nullopt;
}

void ToIdl(const wisdom::CommitmentMessage& in, idl::CommitmentMessage* out) {
  PutString(in.team, &out->team(), "CommitmentMessage.team");
  out->sender(PutRobot(in.sender, "CommitmentMessage.sender"));
  out->addressee(PutRobot(in.addressee, "CommitmentMessage.addressee"));
  out->kind(static_cast<idl::CommitmentKind>(in.kind));
  out->relational_behavior(static_cast<idl::RelationalBehavior>(in.behavior));
  PutString(in.custom_behavior, &out->custom_behavior(), "CommitmentMessage.custom_behavior");
  out->attempt(in.attempt);
  out->requester(PutRobot(in.requester, "CommitmentMessage.requester"));
  out->partner_rank(PutRobot(in.partner_rank, "CommitmentMessage.partner_rank"));
  out->sequence_number(in.sequence);
  out->stamp_ns(in.stamp.count());
}

std::optional<Flaw> FromIdl(const idl::CommitmentMessage& in, const ReceiveLimits& limits,
                            wisdom::CommitmentMessage* out) {
  Checker c(limits);
  out->team = in.team().to_string();
  if (!c.TeamRobot(out->team, in.sender(), "CommitmentMessage.sender") ||
      !c.TeamRobot(out->team, in.addressee(), "CommitmentMessage.addressee", true) ||
      !c.TeamRobot(out->team, in.requester(), "CommitmentMessage.requester") ||
      !c.Robot(in.partner_rank(), "CommitmentMessage.partner_rank") ||
      !c.InEnum(in.kind(), idl::COMMITMENT_STOPPED, "CommitmentMessage.kind") ||
      !c.InEnum(in.relational_behavior(), idl::RELATIONAL_CUSTOM,
                "CommitmentMessage.relational_behavior") ||
      !c.Stamp(in.stamp_ns(), "CommitmentMessage.stamp_ns")) {
    return c.Result();
  }
  out->sender = in.sender();
  out->addressee = in.addressee();
  out->kind = static_cast<wisdom::CommitmentKind>(in.kind());
  out->behavior = static_cast<wisdom::RelationalBehavior>(in.relational_behavior());
  out->custom_behavior = in.custom_behavior().to_string();
  out->attempt = in.attempt();
  out->requester = in.requester();
  out->partner_rank = in.partner_rank();
  out->sequence = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  return std::nullopt;
}

static_assert(static_cast<int>(idl::COMMITMENT_STOPPED) ==
              static_cast<int>(wisdom::CommitmentKind::kStopped));
static_assert(static_cast<int>(idl::RELATIONAL_CUSTOM) ==
              static_cast<int>(wisdom::RelationalBehavior::kCustom));
static_assert(idl::COMMITMENT_BROADCAST == wisdom::kBroadcast);
// The IDL's bit constants are the SyncFlag values.
static_assert(idl::SYNC_READY_TO_RECEIVE ==
              static_cast<unsigned>(wisdom::SyncFlag::kReady2Receive));
static_assert(idl::SYNC_WE_WANT_LONG_PASS ==
              static_cast<unsigned>(wisdom::SyncFlag::kWeWantLongPass));
static_assert(idl::SYNC_COMMITTED == static_cast<unsigned>(wisdom::SyncFlag::kCommitted));
static_assert(idl::SYNC_COMMITTED + 1 == static_cast<unsigned>(wisdom::kNumSyncFlags));

void ToIdl(const wisdom::RefereeCommand& in, idl::RefereeCommand* out) {
  out->command(static_cast<idl::RefereeCommandKind>(in.command));
  PutString(in.target_team, &out->target_team(), "RefereeCommand.target_team");
  if (in.robot < -1 || in.robot > 0x7FFF) {
    throw CommsError("RefereeCommand.robot " + std::to_string(in.robot) + " is outside -1..32767");
  }
  out->robot(static_cast<std::int16_t>(in.robot));
  out->sequence_number(in.sequence);
  out->stamp_ns(in.stamp.count());
}

std::optional<Flaw> FromIdl(const idl::RefereeCommand& in, const ReceiveLimits& limits,
                            wisdom::RefereeCommand* out) {
  Checker c(limits);
  // The command's robot may be of either team: only its range is checked.
  if (!c.InEnum(in.command(), idl::REFEREE_IS_ALIVE, "RefereeCommand.command") ||
      !c.Robot(in.robot(), "RefereeCommand.robot", true) ||
      !c.Stamp(in.stamp_ns(), "RefereeCommand.stamp_ns")) {
    return c.Result();
  }
  out->command = static_cast<wisdom::RefereeCommandKind>(in.command());
  out->target_team = in.target_team().to_string();
  out->robot = in.robot();
  out->sequence = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  return std::nullopt;
}

static_assert(static_cast<int>(idl::REFEREE_IS_ALIVE) + 1 == wisdom::kNumRefereeCommands);
static_assert(static_cast<int>(idl::REFEREE_DROP_BALL) ==
              static_cast<int>(wisdom::RefereeCommandKind::kDropBall));

void ToIdl(const wisdom::NetStateMessage& in, idl::NetState* out) {
  PutString(in.team, &out->team(), "NetState.team");
  out->robot(PutRobot(in.robot, "NetState.robot"));
  out->sequence_number(in.sequence_number);
  out->stamp_ns(in.stamp.count());
  out->tick(in.tick);
  CheckBound(in.nets, wisdom::kMaxNetStateNets, "NetState.nets");
  out->nets().resize(in.nets.size());
  for (std::size_t i = 0; i < in.nets.size(); ++i) {
    const wisdom::RunningNetState& net = in.nets[i];
    idl::RunningNet& o = out->nets()[i];
    PutString(net.path, &o.path(), "NetState.nets[].path");
    PutString(net.net, &o.net(), "NetState.nets[].net");
    CheckBound(net.marked, wisdom::kMaxMarkedPlaces, "NetState.nets[].marked");
    o.marked().resize(net.marked.size());
    for (std::size_t k = 0; k < net.marked.size(); ++k) {
      PutString(net.marked[k].place, &o.marked()[k].place(), "NetState.nets[].marked[].place");
      o.marked()[k].tokens(net.marked[k].tokens);
    }
    o.marked_dropped(net.marked_dropped);
    CheckBound(net.fired, wisdom::kMaxFiredTransitions, "NetState.nets[].fired");
    o.fired().resize(net.fired.size());
    for (std::size_t k = 0; k < net.fired.size(); ++k) {
      PutString(net.fired[k], wisdom::kMaxNetStateName, &o.fired()[k], "NetState.nets[].fired[]");
    }
    o.fired_dropped(net.fired_dropped);
  }
}

std::optional<Flaw> FromIdl(const idl::NetState& in, const ReceiveLimits& limits,
                            wisdom::NetStateMessage* out) {
  Checker c(limits);
  out->team = in.team().to_string();
  if (!c.TeamRobot(out->team, in.robot(), "NetState.robot") ||
      !c.Stamp(in.stamp_ns(), "NetState.stamp_ns") ||
      !c.Bound(in.nets().size(), wisdom::kMaxNetStateNets, "NetState.nets")) {
    return c.Result();
  }
  for (std::size_t i = 0; i < in.nets().size(); ++i) {
    if (!c.Bound(in.nets()[i].marked().size(), wisdom::kMaxMarkedPlaces, "NetState.nets[].marked",
                 i) ||
        !c.Bound(in.nets()[i].fired().size(), wisdom::kMaxFiredTransitions, "NetState.nets[].fired",
                 i)) {
      return c.Result();
    }
    for (std::size_t k = 0; k < in.nets()[i].fired().size(); ++k) {
      if (!c.NameWithin(in.nets()[i].fired()[k], wisdom::kMaxNetStateName,
                        "NetState.nets[].fired[]", i, k)) {
        return c.Result();
      }
    }
  }
  out->robot = in.robot();
  out->sequence_number = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  out->tick = in.tick();
  out->nets.resize(in.nets().size());
  for (std::size_t i = 0; i < in.nets().size(); ++i) {
    const idl::RunningNet& net = in.nets()[i];
    wisdom::RunningNetState& o = out->nets[i];
    o.path = net.path().to_string();
    o.net = net.net().to_string();
    o.marked.resize(net.marked().size());
    for (std::size_t k = 0; k < net.marked().size(); ++k) {
      o.marked[k].place = net.marked()[k].place().to_string();
      o.marked[k].tokens = net.marked()[k].tokens();
    }
    o.marked_dropped = net.marked_dropped();
    o.fired = net.fired();
    o.fired_dropped = net.fired_dropped();
  }
  return std::nullopt;
}

//-------------------------------- devices --------------------------------

void ToIdl(const wisdom::WheelVelocityCommand& in, idl::WheelVelocityCommand* out) {
  out->sequence_number(in.sequence);
  out->stamp_ns(in.stamp.count());
  out->wheel_rad_s(in.wheel_rad_s);
}
std::optional<Flaw> FromIdl(const idl::WheelVelocityCommand& in, const ReceiveLimits& limits,
                            wisdom::WheelVelocityCommand* out) {
  Checker c(limits);
  if (!c.Stamp(in.stamp_ns(), "WheelVelocityCommand.stamp_ns") ||
      !c.Finite(in.wheel_rad_s(), "WheelVelocityCommand.wheel_rad_s")) {
    return c.Result();
  }
  out->sequence = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  out->wheel_rad_s = in.wheel_rad_s();
  return std::nullopt;
}

void ToIdl(const wisdom::KickerCommand& in, idl::KickerCommand* out) {
  if (!(in.strength >= 0.0 && in.strength <= 1.0)) {
    throw CommsError("KickerCommand.strength " + std::to_string(in.strength) +
                     " is outside [0, 1]");
  }
  out->sequence_number(in.sequence);
  out->stamp_ns(in.stamp.count());
  out->strength(in.strength);
  out->lob_angle_rad(in.lob_angle_rad);
}
std::optional<Flaw> FromIdl(const idl::KickerCommand& in, const ReceiveLimits& limits,
                            wisdom::KickerCommand* out) {
  Checker c(limits);
  if (!c.Stamp(in.stamp_ns(), "KickerCommand.stamp_ns") ||
      !c.InRange(in.strength(), 0.0, 1.0, "KickerCommand.strength") ||
      !c.Finite(in.lob_angle_rad(), "KickerCommand.lob_angle_rad")) {
    return c.Result();
  }
  out->sequence = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  out->strength = in.strength();
  out->lob_angle_rad = in.lob_angle_rad();
  return std::nullopt;
}

void ToIdl(const wisdom::BallHandlerCommand& in, idl::BallHandlerCommand* out) {
  out->sequence_number(in.sequence);
  out->stamp_ns(in.stamp.count());
  out->engaged(in.engaged);
  out->drum_rad_s(in.drum_rad_s);
}
std::optional<Flaw> FromIdl(const idl::BallHandlerCommand& in, const ReceiveLimits& limits,
                            wisdom::BallHandlerCommand* out) {
  Checker c(limits);
  if (!c.Stamp(in.stamp_ns(), "BallHandlerCommand.stamp_ns") ||
      !c.Finite(in.drum_rad_s(), "BallHandlerCommand.drum_rad_s")) {
    return c.Result();
  }
  out->sequence = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  out->engaged = in.engaged();
  out->drum_rad_s = in.drum_rad_s();
  return std::nullopt;
}

void ToIdl(const wisdom::OdometryReading& in, idl::OdometryReading* out) {
  out->sequence_number(in.sequence);
  out->stamp_ns(in.stamp.count());
  out->ticks(in.ticks);
  out->gyro_rad_s(in.gyro_rad_s);
  out->battery_percent(in.battery_percent);
}
std::optional<Flaw> FromIdl(const idl::OdometryReading& in, const ReceiveLimits& limits,
                            wisdom::OdometryReading* out) {
  Checker c(limits);
  if (!c.Stamp(in.stamp_ns(), "OdometryReading.stamp_ns") ||
      !c.Finite(in.gyro_rad_s(), "OdometryReading.gyro_rad_s") ||
      !c.Finite(in.battery_percent(), "OdometryReading.battery_percent")) {
    return c.Result();
  }
  out->sequence = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  out->ticks = in.ticks();
  out->gyro_rad_s = in.gyro_rad_s();
  out->battery_percent = in.battery_percent();
  return std::nullopt;
}

namespace {
int ChannelsOf(const std::string& encoding) {
  if (encoding == "rgb8" || encoding == "bgr8") return 3;
  if (encoding == "mono8") return 1;
  return 0;
}
}  // namespace

void ToIdl(const wisdom::CameraFrame& in, idl::CameraFrame* out) {
  const int channels = ChannelsOf(in.encoding);
  if (channels == 0) {
    throw CommsError("CameraFrame.encoding '" + in.encoding +
                     "' is unknown (expected rgb8, bgr8 or mono8)");
  }
  if (in.width < 0 || in.width > 0xFFFF || in.height < 0 || in.height > 0xFFFF) {
    throw CommsError("CameraFrame size " + std::to_string(in.width) + "x" +
                     std::to_string(in.height) + " is outside 0..65535");
  }
  const std::size_t expected =
      static_cast<std::size_t>(in.width) * static_cast<std::size_t>(in.height) * channels;
  if (in.data.size() != expected) {
    throw CommsError("CameraFrame.data has " + std::to_string(in.data.size()) + " bytes; a " +
                     std::to_string(in.width) + "x" + std::to_string(in.height) + " " +
                     in.encoding + " frame has " + std::to_string(expected));
  }
  out->sequence_number(in.sequence);
  out->stamp_ns(in.stamp.count());
  out->width(static_cast<std::uint16_t>(in.width));
  out->height(static_cast<std::uint16_t>(in.height));
  PutString(in.encoding, &out->encoding(), "CameraFrame.encoding");
  out->data(in.data);
}
std::optional<Flaw> FromIdl(const idl::CameraFrame& in, const ReceiveLimits& limits,
                            wisdom::CameraFrame* out) {
  Checker c(limits);
  if (!c.Stamp(in.stamp_ns(), "CameraFrame.stamp_ns")) return c.Result();
  out->encoding = in.encoding().to_string();
  const int channels = ChannelsOf(out->encoding);
  if (channels == 0) {
    c.Fail("CameraFrame.encoding", 0, 0, "'" + out->encoding + "'", "rgb8, bgr8 or mono8");
    return c.Result();
  }
  const std::size_t expected =
      static_cast<std::size_t>(in.width()) * static_cast<std::size_t>(in.height()) * channels;
  if (in.data().size() != expected) {
    c.Fail("CameraFrame.data", 0, 0, std::to_string(in.data().size()) + " bytes",
           std::to_string(expected) + " for a " + std::to_string(in.width()) + "x" +
               std::to_string(in.height()) + " " + out->encoding + " frame");
    return c.Result();
  }
  out->sequence = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  out->width = in.width();
  out->height = in.height();
  out->data = in.data();
  return std::nullopt;
}

void ToIdl(const wisdom::CameraDetections& in, idl::CameraDetections* out) {
  CheckBound(in.detections, wisdom::kMaxDetections, "CameraDetections.detections");
  out->sequence_number(in.sequence);
  out->stamp_ns(in.stamp.count());
  out->detections().resize(in.detections.size());
  for (std::size_t i = 0; i < in.detections.size(); ++i) {
    idl::Detection& d = out->detections()[i];
    d.kind(static_cast<idl::DetectionKind>(in.detections[i].kind));
    d.range_m(in.detections[i].range_m);
    d.bearing_rad(in.detections[i].bearing_rad);
    d.confidence(in.detections[i].confidence);
  }
}
std::optional<Flaw> FromIdl(const idl::CameraDetections& in, const ReceiveLimits& limits,
                            wisdom::CameraDetections* out) {
  Checker c(limits);
  if (!c.Stamp(in.stamp_ns(), "CameraDetections.stamp_ns") ||
      !c.Bound(in.detections().size(), wisdom::kMaxDetections, "CameraDetections.detections")) {
    return c.Result();
  }
  for (std::size_t i = 0; i < in.detections().size(); ++i) {
    const idl::Detection& d = in.detections()[i];
    if (!c.InEnum(d.kind(), idl::DETECTION_LINE_POINT, "CameraDetections.detections[].kind", i) ||
        !c.Finite(d.range_m(), "CameraDetections.detections[].range_m", i) ||
        !c.Finite(d.bearing_rad(), "CameraDetections.detections[].bearing_rad", i) ||
        !c.Finite(d.confidence(), "CameraDetections.detections[].confidence", i)) {
      return c.Result();
    }
  }
  out->sequence = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  out->detections.resize(in.detections().size());
  for (std::size_t i = 0; i < in.detections().size(); ++i) {
    const idl::Detection& d = in.detections()[i];
    out->detections[i] = {static_cast<wisdom::DetectionKind>(d.kind()), d.range_m(),
                          d.bearing_rad(), d.confidence()};
  }
  return std::nullopt;
}
static_assert(static_cast<int>(idl::DETECTION_LINE_POINT) ==
              static_cast<int>(wisdom::DetectionKind::kLinePoint));

//-------------------------------- simulator --------------------------------

void ToIdl(const SimClockTick& in, idl::SimClock* out) {
  out->step(in.step);
  out->sim_time_ns(in.sim_time.count());
  out->real_time_factor(in.real_time_factor);
  out->paused(in.paused);
}
std::optional<Flaw> FromIdl(const idl::SimClock& in, const ReceiveLimits& limits,
                            SimClockTick* out) {
  // The simulator's clock is the receivers' clock: its time is not checked
  // against them.
  Checker c(limits);
  if (std::isnan(in.real_time_factor())) {
    c.Fail("SimClock.real_time_factor", 0, 0, "nan", "a number");
    return c.Result();
  }
  out->step = in.step();
  out->sim_time = wisdom::Time(in.sim_time_ns());
  out->real_time_factor = in.real_time_factor();
  out->paused = in.paused();
  return std::nullopt;
}

void ToIdl(const SimTickDone& in, idl::SimTickDone* out) {
  out->sim_time_ns(in.sim_time.count());
  out->ticks(in.ticks);
}
std::optional<Flaw> FromIdl(const idl::SimTickDone& in, const ReceiveLimits& /*limits*/,
                            SimTickDone* out) {
  // Sim time a robot is done with, checked by the world's lockstep gate.
  out->sim_time = wisdom::Time(in.sim_time_ns());
  out->ticks = in.ticks();
  return std::nullopt;
}

void ToIdl(const BallPlacement& in, idl::BallPlacement* out) {
  out->sequence_number(in.sequence_number);
  out->stamp_ns(in.stamp.count());
  out->position(ToIdl(in.position));
}
std::optional<Flaw> FromIdl(const idl::BallPlacement& in, const ReceiveLimits& limits,
                            BallPlacement* out) {
  Checker c(limits);
  if (!c.Stamp(in.stamp_ns(), "BallPlacement.stamp_ns") ||
      !c.Finite(in.position(), "BallPlacement.position")) {
    return c.Result();
  }
  out->sequence_number = in.sequence_number();
  out->stamp = wisdom::Time(in.stamp_ns());
  out->position = FromIdl(in.position());
  return std::nullopt;
}

void ToIdl(const GroundTruth& in, idl::GroundTruth* out) {
  CheckBound(in.robots, kMaxTruthBodies, "GroundTruth.robots");
  out->step(in.step);
  out->sim_time_ns(in.sim_time.count());
  out->robots().resize(in.robots.size());
  for (std::size_t i = 0; i < in.robots.size(); ++i) {
    idl::BodyTruth& b = out->robots()[i];
    PutString(in.robots[i].team, &b.team(), "GroundTruth.robots[].team");
    b.robot(PutRobot(in.robots[i].robot, "GroundTruth.robots[].robot"));
    b.pose(ToIdl(in.robots[i].pose));
    b.velocity(ToIdl(in.robots[i].velocity));
    b.angular_velocity(in.robots[i].angular_velocity);
  }
  idl::BallTruth& ball = out->ball();
  ball.position(in.ball.position);
  ball.velocity(in.ball.velocity);
  PutString(in.ball.held_by_team, &ball.held_by_team(), "GroundTruth.ball.held_by_team");
  if (in.ball.held_by_robot < -1 || in.ball.held_by_robot > 0x7FFF) {
    throw CommsError("GroundTruth.ball.held_by_robot " + std::to_string(in.ball.held_by_robot) +
                     " is outside -1..32767");
  }
  ball.held_by_robot(static_cast<std::int16_t>(in.ball.held_by_robot));
}
std::optional<Flaw> FromIdl(const idl::GroundTruth& in, const ReceiveLimits& limits,
                            GroundTruth* out) {
  Checker c(limits);
  if (!c.Bound(in.robots().size(), kMaxTruthBodies, "GroundTruth.robots") ||
      !c.Finite(in.ball().position(), "GroundTruth.ball.position") ||
      !c.Finite(in.ball().velocity(), "GroundTruth.ball.velocity") ||
      !c.Robot(in.ball().held_by_robot(), "GroundTruth.ball.held_by_robot", true)) {
    return c.Result();
  }
  for (std::size_t i = 0; i < in.robots().size(); ++i) {
    const idl::BodyTruth& b = in.robots()[i];
    if (!c.Robot(b.robot(), "GroundTruth.robots[].robot", false, i) ||
        !c.Finite(b.pose(), "GroundTruth.robots[].pose", i) ||
        !c.Finite(b.velocity(), "GroundTruth.robots[].velocity", i) ||
        !c.Finite(b.angular_velocity(), "GroundTruth.robots[].angular_velocity", i)) {
      return c.Result();
    }
  }
  out->step = in.step();
  out->sim_time = wisdom::Time(in.sim_time_ns());
  out->robots.resize(in.robots().size());
  for (std::size_t i = 0; i < in.robots().size(); ++i) {
    const idl::BodyTruth& b = in.robots()[i];
    out->robots[i] = {b.team().to_string(), b.robot(), FromIdl(b.pose()), FromIdl(b.velocity()),
                      b.angular_velocity()};
  }
  out->ball.position = in.ball().position();
  out->ball.velocity = in.ball().velocity();
  out->ball.held_by_team = in.ball().held_by_team().to_string();
  out->ball.held_by_robot = in.ball().held_by_robot();
  return std::nullopt;
}

}  // namespace petrel::comms::internal
