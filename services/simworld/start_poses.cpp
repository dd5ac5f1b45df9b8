#include "start_poses.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "team_frame.h"

namespace petrel::simworld {

namespace {

[[noreturn]] void Fail(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}

double Number(const nlohmann::json& v, const std::string& where, const char* what) {
  if (!v.is_number()) Fail(where, std::string(what) + " is not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) Fail(where, std::string(what) + " is not finite");
  return d;
}

}  // namespace

void ApplyStartPoses(const std::string& path, sim::WorldSpec* spec) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the start poses");
  sim::WorldSpec out = *spec;
  std::set<std::pair<std::size_t, int>> given;
  const double half_x = spec->field.length / 2.0 + spec->field.run_off;
  const double half_y = spec->field.width / 2.0 + spec->field.run_off;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = path + ":" + std::to_string(number);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      Fail(where, std::string("not JSON (") + e.what() + ")");
    }
    if (!j.is_object() || !j.contains("team") || !j.contains("robot") || !j.contains("pose")) {
      Fail(where, R"(expected {"team": NAME, "robot": N, "pose": [x, y, theta]})");
    }
    if (!j["team"].is_string()) Fail(where, "team is not a string");
    const std::string team = j["team"].get<std::string>();
    std::size_t t = 0;
    while (t < out.teams.size() && out.teams[t].name != team) ++t;
    if (t == out.teams.size()) {
      std::string names;
      for (const auto& ts : out.teams) names += (names.empty() ? "" : ", ") + ts.name;
      Fail(where, "no team \"" + team + "\" in this world (teams: " + names + ")");
    }
    if (!j["robot"].is_number_integer()) Fail(where, "robot is not an integer");
    const int robot = j["robot"].get<int>();
    const int size = static_cast<int>(out.teams[t].start_poses.size());
    if (robot < 0 || robot >= size) {
      Fail(where,
           team + " has robots 0.." + std::to_string(size - 1) + ", not " + std::to_string(robot));
    }
    if (!given.insert({t, robot}).second) {
      Fail(where, team + " robot " + std::to_string(robot) + " is given twice");
    }
    const nlohmann::json& p = j["pose"];
    if (!p.is_array() || p.size() != 3) Fail(where, "pose is not [x, y, theta]");
    const wisdom::Pose2D team_pose{Number(p[0], where, "x"), Number(p[1], where, "y"),
                                   Number(p[2], where, "theta")};
    if (std::abs(team_pose.x) > half_x || std::abs(team_pose.y) > half_y) {
      std::ostringstream s;
      s << "pose " << team_pose.x << "," << team_pose.y
        << " is off the field (expected |x| <= " << half_x << ", |y| <= " << half_y << ")";
      Fail(where, s.str());
    }
    // The frame rotation is its own inverse (team_frame.h).
    out.teams[t].start_poses[static_cast<std::size_t>(robot)] =
        ToTeamFrame(team_pose, static_cast<int>(t));
  }
  *spec = std::move(out);
}

}  // namespace petrel::simworld
