#pragma once
/// @file
/// WorldInfo: what a robot tells its teammates about itself and the world, many
/// times a second. The world model keeps the latest one of every teammate.

#include <cstdint>
#include <string>
#include <vector>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/geometry.h"
#include "petrel/wisdom/pass_choice.h"

namespace petrel::wisdom {

/// The synchronism flags of the thesis (section 2.5.4, 3.4): an action sets one
/// in the robot's own WorldInfo and a teammate's predicate reads it. The values
/// are bit positions on the wire; bits 9-31 are free for new flags, and
/// WorldInfo::custom_flags carries flags by name for other domains.
enum class SyncFlag : std::uint32_t {
  kReady2Receive = 0,     ///< SendReady2Receive -> Ready2ReceiveFoul / PartnerReady2Receive
  kFoulTaken = 1,         ///< SendFoulTaken -> OurFoulTaken
  kPassDone = 2,          ///< SendPassDone -> PassDone
  kDynamicPassEnded = 3,  ///< SendDynamicPassEnded -> DynamicPassEnded
  kPenaltyTaken = 4,      ///< SendPenaltyTaken -> PenaltyTaken
  kDoingShortPass = 5,    ///< end of the dynamic-pass commitment -> DoingShortPass
  kDoingLongPass = 6,     ///< end of the dynamic-pass commitment -> DoingLongPass
  kWeWantLongPass = 7,    ///< team strategy switch read by ShouldFindPassPosition
  kCommitted = 8,  ///< the sender has sent COMMITTED in its current attempt (CommittedPartner)
};
/// Number of flags defined above.
inline constexpr int kNumSyncFlags = 9;
/// The flag's name as the thesis writes it, e.g. "Ready2Receive".
const char* SyncFlagName(SyncFlag flag);

/// The set of synchronism flags a robot currently raises.
class SyncFlags {
 public:
  SyncFlags() = default;
  explicit SyncFlags(std::uint32_t bits) : bits_(bits) {}
  bool test(SyncFlag f) const { return (bits_ >> static_cast<std::uint32_t>(f)) & 1u; }
  void set(SyncFlag f, bool value = true) {
    const std::uint32_t mask = 1u << static_cast<std::uint32_t>(f);
    bits_ = value ? (bits_ | mask) : (bits_ & ~mask);
  }
  void reset(SyncFlag f) { set(f, false); }
  std::uint32_t bits() const { return bits_; }
  friend bool operator==(SyncFlags a, SyncFlags b) { return a.bits_ == b.bits_; }
  friend bool operator!=(SyncFlags a, SyncFlags b) { return !(a == b); }

 private:
  std::uint32_t bits_ = 0;
};

/// A robot's estimate of the ball, in the field frame.
struct BallEstimate {
  bool visible = false;     ///< seen by this robot's own camera in the last frame
  Vec2 position;            ///< [m]
  Vec2 velocity;            ///< [m/s]
  double confidence = 0.0;  ///< in [0, 1]; 0 means "no estimate"
  Duration age{0};          ///< time since the estimate was last corrected by a measurement

  friend bool operator==(const BallEstimate& a, const BallEstimate& b) {
    return a.visible == b.visible && a.position == b.position && a.velocity == b.velocity &&
           a.confidence == b.confidence && a.age == b.age;
  }
};

/// An obstacle (robot, referee, unknown) seen by a robot, in the field frame.
struct Obstacle {
  Vec2 position;            ///< centre [m]
  Vec2 velocity;            ///< [m/s]
  double radius = 0.25;     ///< [m]
  double confidence = 0.0;  ///< in [0, 1]

  friend bool operator==(const Obstacle& a, const Obstacle& b) {
    return a.position == b.position && a.velocity == b.velocity && a.radius == b.radius &&
           a.confidence == b.confidence;
  }
};

/// At most this many obstacles travel in one WorldInfo (the wire bound).
inline constexpr std::size_t kMaxObstacles = 32;
/// At most this many custom flags travel in one WorldInfo (the wire bound).
inline constexpr std::size_t kMaxCustomFlags = 16;
/// Team names, role and flag names are at most this long on the wire.
inline constexpr std::size_t kMaxNameLength = 31;
/// Behaviour names are at most this long on the wire.
inline constexpr std::size_t kMaxBehaviorNameLength = 63;
/// WorldInfo::battery_level of a robot that does not know its battery.
inline constexpr double kBatteryUnknown = -1.0;

/// What one robot publishes about itself; keyed on the bus by (team, robot).
struct WorldInfo {
  std::string team;            ///< team name (key)
  int robot = 0;               ///< robot number within the team, 0..255 (key)
  std::uint64_t sequence = 0;  ///< incremented by the sender for every message
  Time stamp{0};               ///< sender's clock when the information was valid

  Pose2D pose;                       ///< posture estimate
  PoseCovariance pose_covariance{};  ///< covariance of pose (x, y, theta)
  Vec2 velocity;                     ///< linear velocity in the field frame [m/s]
  double angular_velocity = 0;       ///< [rad/s]
  /// Where the robot is going: its navigation goal, or its pose when it is not
  /// navigating (standing, turning on the spot, stopped by the referee).
  Pose2D target_pose;
  /// Charge of the drive battery in percent, 0..100; kBatteryUnknown (-1)
  /// when the robot cannot tell (no battery reading).
  double battery_level = kBatteryUnknown;

  bool motors_on = false;           ///< motor boards powered
  bool running = false;             ///< the robot plays (motors on and not stopped by a human)
  bool kicker_operational = false;  ///< KickerOn
  bool has_ball = false;            ///< the ball handler holds the ball
  bool is_goalkeeper = false;       ///< this robot is the team's keeper

  BallEstimate ball;
  std::vector<Obstacle> obstacles;  ///< at most kMaxObstacles

  std::string role;      ///< the role net running now, e.g. "RoleAttacker"
  std::string behavior;  ///< the behaviour net running now, e.g. "BehaviorBaseAttack"
  SyncFlags sync;        ///< synchronism flags raised
  std::vector<std::string>
      custom_flags;  ///< further raised flags by name (at most kMaxCustomFlags)
  /// The robot's last dynamic-pass choice, made when it asked for the pass
  /// (ShortPassMoreLikely); not valid before its first.
  PassOutlook pass_outlook;

  friend bool operator==(const WorldInfo& a, const WorldInfo& b);
  friend bool operator!=(const WorldInfo& a, const WorldInfo& b) { return !(a == b); }
};

}  // namespace petrel::wisdom
