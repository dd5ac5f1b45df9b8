#pragma once
/// @file
/// The worldstate uplink of the RefBox protocol: what a team tells the box
/// about itself, as MSLWMD JSON (the box's schema, in
/// shared/conformance/msl-refbox/MSLWMD-schema.json), built from the team's
/// WorldInfo. See docs/deploy.md for the mapping.

#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "petrel/wisdom/world_info.h"

namespace petrel::refbox {

/// Robots heard longer ago than this are left out of the worldstate.
inline constexpr std::chrono::milliseconds kUplinkMaxAge{1000};
/// The uplink's period.
inline constexpr std::chrono::milliseconds kUplinkPeriod{100};

/// One robot's latest WorldInfo and how long ago the uplink received it.
struct UplinkRobot {
  wisdom::WorldInfo info;
  std::chrono::milliseconds age{0};  ///< since it arrived (the uplink's own clock)
};

/// The MSLWMD object of team @p team_name from @p robots:
/// - robots: those no older than kUplinkMaxAge, by robot number: id, pose
///   [x, y, theta], targetPose (WorldInfo::target_pose), velocity [vx, vy, w],
///   intention (the behaviour net running, else the role), batteryLevel in
///   percent (left out when the robot does not know it: the schema wants a
///   number), ballEngaged 0/1 (has_ball);
/// - balls: the robots' ball reports fused as a robot fuses its teammates'
///   (atlas::CooperativeBall, at the newest robot stamp; the team's clock is
///   common), position [x, y, 0], velocity [vx, vy, 0], confidence; empty when
///   no robot knows where the ball is;
/// - obstacles: every robot's obstacles, merged when closer than 0.5 m (the
///   more confident kept), without those within 0.5 m of a listed teammate;
///   position, velocity, radius, confidence;
/// - intention: the distinct roles of the listed robots in robot order,
///   comma separated ("" without robots);
/// - ageMs: the age of the oldest robot listed (0 without robots).
/// Lengths in m, angles in rad, as on the bus.
nlohmann::json BuildWorldState(const std::string& team_name, std::vector<UplinkRobot> robots);

/// BuildWorldState as a frame on the socket: compact JSON + NUL.
std::string FormatWorldStateFrame(const std::string& team_name, std::vector<UplinkRobot> robots);

}  // namespace petrel::refbox
