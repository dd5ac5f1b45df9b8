#pragma once
/// @file
/// What the simulated world is made of: the field, the ball, the robots and
/// their devices. A WorldSpec is plain data; Model::Create compiles it into a
/// MuJoCo model. Defaults follow the thesis robots (section 4.1.1) and the MSL
/// rules of 2010.

#include <cstdint>
#include <string>
#include <vector>

#include "petrel/wisdom/field_geometry.h"
#include "petrel/wisdom/geometry.h"

namespace petrel::sim {

/// The omnidirectional camera as rendered: a ring of pinhole panels looking
/// outwards and down from the top of the robot, tiled into one image. Panel k
/// looks towards yaw = 2 pi k / num_panels (robot frame, counter-clockwise from
/// ahead); panels are tiled row-major, `columns` per row.
struct CameraRigSpec {
  double height = 0.80;               ///< optical centre above the floor [m]
  double pitch_down_deg = 38.0;       ///< every panel's optical axis below horizontal [deg]
  double horizontal_fov_deg = 104.0;  ///< > 90: neighbours overlap, no blind yaw
  int num_panels = 4;
  int columns = 2;
  int width = 320;  ///< whole tiled image [px]
  int height_px = 240;
  double znear = 0.05;  ///< near clipping plane [m]
  double zfar = 30.0;   ///< far clipping plane [m]

  int rows() const { return (num_panels + columns - 1) / columns; }
  int panel_width() const { return width / columns; }
  int panel_height() const { return height_px / rows(); }
};

/// One robot's body and devices (thesis 4.1.1: three Swedish wheels, 500 CPR
/// encoders behind a 21:1 gear, a strength-controlled kicker, a rolling drum).
struct RobotSpec {
  double body_radius = 0.24;   ///< cylinder radius [m]
  double body_height = 0.30;   ///< cylinder height [m]; the camera mast rises above
  double mass = 30.0;          ///< [kg]
  double wheel_radius = 0.05;  ///< [m]
  double wheel_base = 0.175;   ///< wheel contact distance from the centre [m]
  /// Wheel positions, counter-clockwise from ahead [deg]; each wheel drives
  /// tangentially (counter-clockwise positive).
  double wheel_angles_deg[3] = {60.0, 180.0, 300.0};
  double max_wheel_rad_s = 80.0;      ///< motor no-load speed at the wheel [rad/s]
  double max_linear_accel = 4.0;      ///< motor force limit / mass [m/s^2]
  double max_angular_accel = 40.0;    ///< motor torque limit / inertia [rad/s^2]
  double drive_time_constant = 0.05;  ///< velocity loop of the motor boards [s]
  int encoder_cpr = 500;              ///< counts per motor revolution (x4 in quadrature)
  double gear_ratio = 21.0;
  double encoder_slip_stddev = 0.01;    ///< relative wheel-speed noise per step
  double gyro_noise_stddev = 0.01;      ///< white noise per sample [rad/s]
  double gyro_bias_stddev = 0.002;      ///< constant bias drawn per robot [rad/s]
  double kick_max_speed = 8.0;          ///< ball speed at full strength [m/s]
  double kick_recharge_s = 0.5;         ///< the kicker fires at most this often
  double handler_max_accel = 6.0;       ///< the drum holds the ball up to this [m/s^2]
  double handler_lose_distance = 0.07;  ///< ball further than this from the hold point is lost [m]
  /// The drive battery, a plain energy budget: the computer and boards draw
  /// battery_idle_w, the drive its mechanical work / drive_efficiency. Each
  /// robot starts with a charge drawn (seeded) in [battery_start_min, 100] %.
  double battery_capacity_wh = 150.0;  ///< full [Wh] (24 V, 6.25 Ah)
  double battery_idle_w = 30.0;        ///< [W]
  double drive_efficiency = 0.6;       ///< mechanical work per electric energy
  double battery_start_min = 90.0;     ///< [%]
  CameraRigSpec camera;

  /// Quadrature counts per wheel radian: 4 * CPR * gear / (2 pi).
  double ticks_per_wheel_rad() const;
  /// Distance from the robot centre to the held ball's centre [m].
  double hold_distance(double ball_radius) const { return body_radius + ball_radius + 0.005; }
};

/// The ball: FIFA size 5 with rolling friction, so a kicked ball slows and stops.
struct BallSpec {
  double radius = 0.11;  ///< [m]
  double mass = 0.43;    ///< [kg]
  double sliding_friction = 0.8;
  double rolling_friction = 0.006;  ///< MuJoCo rolling friction coefficient [m]: ~0.4 m/s^2
  double linear_damping = 0.02;     ///< air drag [N s/m]
};

/// One team and where its robots stand when the world starts.
struct TeamSpec {
  std::string name = "cyan";
  std::vector<wisdom::Pose2D> start_poses;  ///< one per robot, field frame of the world
  double rgba[4] = {0.0, 0.8, 0.9, 1.0};    ///< marker colour
};

/// The whole world.
struct WorldSpec {
  wisdom::FieldGeometry field;
  BallSpec ball;
  RobotSpec robot;
  std::vector<TeamSpec> teams;  ///< at most 2 teams of at most 5 robots
  double timestep = 0.005;      ///< physics step [s]
  std::uint64_t seed = 1;       ///< every noise source is seeded from this
  wisdom::Vec2 ball_start;      ///< ball position at reset [m]
  bool render_support = true;   ///< add cameras and an offscreen buffer to the MJCF

  /// Two teams ("cyan" attacking +x, "magenta" attacking -x) of @p per_team
  /// robots in a kick-off formation. @pre 0 <= per_team <= 5.
  static WorldSpec Match(int per_team);
  /// Total number of robots.
  int num_robots() const;
};

}  // namespace petrel::sim
