#pragma once
/// @file
/// Functions that advance, drive and observe a simulated world. Each takes the
/// constant Model first and the mutable State last (MuJoCo's order).
///
/// Frames: the world frame is the field frame of the first team (origin at the
/// centre spot, +x towards the goal that team attacks). Robot frame: +x ahead,
/// +y left. Angles counter-clockwise.

#include <array>
#include <cstdint>
#include <vector>

#include "petrel/sim/model.h"
#include "petrel/sim/state.h"
#include "petrel/wisdom/geometry.h"

namespace petrel::sim {

//---------------------------------------- stepping ----------------------------------------------

/// Puts robots at their start poses and the ball at its start, zeroes every
/// velocity, command and counter, and reseeds the noise from the spec's seed.
void Reset(const Model& model, State* state);

/// Advances the world by one timestep: motor boards track the wheel commands,
/// ball handlers hold or lose the ball, MuJoCo integrates, encoders count.
/// @pre @p state was made from @p model.
void Step(const Model& model, State* state);

//---------------------------------------- actuators ---------------------------------------------

/// Sets the angular velocity set points of robot @p robot's three wheels
/// [rad/s]; the motor boards track them within the drive's force limits.
/// @throws std::out_of_range if @p robot is not a robot index.
void SetWheelVelocities(const Model& model, int robot, const std::array<double, 3>& wheel_rad_s,
                        State* state);

/// Lowers (engaged) or lifts the rolling drum; a positive @p drum_rad_s pulls
/// the ball in. An engaged, turning drum grabs a ball that comes into the
/// mouth and holds it up to RobotSpec::handler_max_accel.
void SetBallHandler(const Model& model, int robot, bool engaged, double drum_rad_s, State* state);

/// What a kick did.
enum class KickResult {
  kKicked,      ///< the ball was in the kicker zone and got the impulse
  kMissed,      ///< the kicker fired but no ball was in its zone
  kRecharging,  ///< fired too soon after the last kick: nothing happened
};

/// Fires robot @p robot's kicker now: a ball in the kicker zone (in front of the
/// mouth) gets a velocity change of @p strength * kick_max_speed along the
/// robot's heading, raised by @p lob_angle_rad. A held ball is released.
/// @p strength is clamped to [0, 1], @p lob_angle_rad to [0, 1.2].
KickResult Kick(const Model& model, int robot, double strength, double lob_angle_rad, State* state);

/// One robot's kicker firing, for KickTogether.
struct KickOrder {
  int robot = 0;
  double strength = 0.0;
  double lob_angle_rad = 0.0;
};

/// Fires the kickers of @p orders at the same instant (the kicks the robots
/// sent for one step). Each is Kick(), except that a robot's zone is tested
/// on the ball as it was before any of them, and the velocity changes add
/// (kick i changes the ball's velocity by what Kick() alone would have, from
/// the same start): the outcome does not depend on the order of @p orders, so
/// no team wins a duel by its robot numbers. A robot named twice kicks once
/// (the second is kRecharging). Returns one result per order, in order.
/// @throws std::out_of_range if a robot is not a robot index.
std::vector<KickResult> KickTogether(const Model& model, const std::vector<KickOrder>& orders,
                                     State* state);

//---------------------------------------- placing -----------------------------------------------

/// Moves robot @p robot to @p pose (world frame) at rest.
void PlaceRobot(const Model& model, int robot, const wisdom::Pose2D& pose, State* state);

/// Moves the ball to @p position (on the floor) with @p velocity, not spinning
/// except for rolling; releases it from any handler.
void PlaceBall(const Model& model, const wisdom::Vec2& position, const wisdom::Vec2& velocity,
               State* state);

//---------------------------------------- ground truth ------------------------------------------

/// True state of one robot (world frame).
struct RobotTruth {
  wisdom::Pose2D pose;
  wisdom::Vec2 velocity;          ///< [m/s]
  double angular_velocity = 0.0;  ///< [rad/s]
};

/// True state of the ball (world frame).
struct BallTruth {
  std::array<double, 3> position{};  ///< [m], z up
  std::array<double, 3> velocity{};  ///< [m/s]
  int held_by = -1;                  ///< robot index of the handler holding it, or -1
};

RobotTruth GetRobotTruth(const Model& model, const State& state, int robot);
BallTruth GetBallTruth(const Model& model, const State& state);

//---------------------------------------- sensors -----------------------------------------------

/// Cumulative quadrature counts of robot @p robot's wheel encoders since the
/// last reset (RobotSpec::ticks_per_wheel_rad per wheel radian, with slip noise).
std::array<std::int64_t, 3> ReadEncoders(const Model& model, const State& state, int robot);

/// One sample of robot @p robot's rate gyro [rad/s]: true yaw rate plus the
/// robot's constant bias plus white noise (draws from the state's generator).
double ReadGyro(const Model& model, int robot, State* state);

/// Charge left in robot @p robot's drive battery [%, 0..100] (RobotSpec's
/// battery: idle draw plus the drive's work since the reset; it stays at 0
/// when empty, the simulated robot drives on).
double ReadBattery(const Model& model, const State& state, int robot);

}  // namespace petrel::sim
