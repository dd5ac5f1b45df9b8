#include "petrel/refbox/worldstate.h"

#include <algorithm>
#include <cmath>

#include "petrel/atlas/cooperative_ball.h"

namespace petrel::refbox {
namespace {

using nlohmann::json;

// Two obstacles (or an obstacle and a teammate) closer than this are one: the
// distance Body::Sense uses to tell a teammate the camera saw.
constexpr double kSameObstacle = 0.5;

// A coordinate: the schema allows null where a robot's value is not a number.
json Num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
json Triple(double a, double b, double c) {
  return json::array({Num(a), Num(b), Num(c)});
}

bool Finite(const wisdom::Obstacle& o) {
  return std::isfinite(o.position.x) && std::isfinite(o.position.y) &&
         std::isfinite(o.velocity.x) && std::isfinite(o.velocity.y) && std::isfinite(o.radius) &&
         std::isfinite(o.confidence);
}

}  // namespace

json BuildWorldState(const std::string& team_name, std::vector<UplinkRobot> robots) {
  robots.erase(std::remove_if(robots.begin(), robots.end(),
                              [](const UplinkRobot& r) { return r.age > kUplinkMaxAge; }),
               robots.end());
  std::sort(robots.begin(), robots.end(),
            [](const UplinkRobot& a, const UplinkRobot& b) { return a.info.robot < b.info.robot; });

  json out_robots = json::array();
  std::string intention;
  std::vector<std::string> roles;
  std::chrono::milliseconds oldest{0};
  std::vector<wisdom::WorldInfo> infos;
  wisdom::Time newest_stamp{0};
  bool any_stamp = false;
  for (const UplinkRobot& r : robots) {
    const wisdom::WorldInfo& w = r.info;
    json robot = {{"id", w.robot},
                  {"pose", Triple(w.pose.x, w.pose.y, w.pose.theta)},
                  {"targetPose", Triple(w.target_pose.x, w.target_pose.y, w.target_pose.theta)},
                  {"velocity", Triple(w.velocity.x, w.velocity.y, w.angular_velocity)},
                  {"intention", w.behavior.empty() ? w.role : w.behavior},
                  {"ballEngaged", w.has_ball ? 1 : 0}};
    if (std::isfinite(w.battery_level) && w.battery_level >= 0.0) {
      robot["batteryLevel"] = w.battery_level;
    }
    out_robots.push_back(std::move(robot));
    if (!w.role.empty() && std::find(roles.begin(), roles.end(), w.role) == roles.end()) {
      roles.push_back(w.role);
      intention += (intention.empty() ? "" : ", ") + w.role;
    }
    oldest = std::max(oldest, r.age);
    infos.push_back(w);
    if (!any_stamp || w.stamp > newest_stamp) newest_stamp = w.stamp;
    any_stamp = true;
  }

  json balls = json::array();
  const atlas::CooperativeBall fusion;
  const wisdom::BallEstimate ball = fusion.Fuse(
      wisdom::BallEstimate{}, 0.0, atlas::CooperativeBall::ReportsOf(infos), newest_stamp);
  if (ball.confidence > 0.0 && std::isfinite(ball.position.x) && std::isfinite(ball.position.y)) {
    balls.push_back({{"position", Triple(ball.position.x, ball.position.y, 0.0)},
                     {"velocity", Triple(ball.velocity.x, ball.velocity.y, 0.0)},
                     {"confidence", ball.confidence}});
  }

  std::vector<wisdom::Obstacle> merged;
  for (const wisdom::WorldInfo& w : infos) {
    for (const wisdom::Obstacle& o : w.obstacles) {
      if (!Finite(o)) continue;
      const bool teammate =
          std::any_of(infos.begin(), infos.end(), [&](const wisdom::WorldInfo& t) {
            return wisdom::Distance(t.pose.position(), o.position) < kSameObstacle;
          });
      if (teammate) continue;
      auto same = std::find_if(merged.begin(), merged.end(), [&](const wisdom::Obstacle& m) {
        return wisdom::Distance(m.position, o.position) < kSameObstacle;
      });
      if (same == merged.end()) {
        merged.push_back(o);
      } else if (o.confidence > same->confidence) {
        *same = o;
      }
    }
  }
  json obstacles = json::array();
  for (const wisdom::Obstacle& o : merged) {
    obstacles.push_back({{"position", {o.position.x, o.position.y}},
                         {"velocity", {o.velocity.x, o.velocity.y}},
                         {"radius", o.radius},
                         {"confidence", o.confidence}});
  }

  return {{"type", "worldstate"},      {"teamName", team_name},
          {"intention", intention},    {"robots", std::move(out_robots)},
          {"balls", std::move(balls)}, {"obstacles", std::move(obstacles)},
          {"ageMs", oldest.count()}};
}

std::string FormatWorldStateFrame(const std::string& team_name, std::vector<UplinkRobot> robots) {
  // Names come from the bus: bytes that are not UTF-8 become U+FFFD, not an exception.
  return BuildWorldState(team_name, std::move(robots))
             .dump(-1, ' ', false, json::error_handler_t::replace) +
         '\0';
}

}  // namespace petrel::refbox
