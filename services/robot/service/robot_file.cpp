#include "robot_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "petrel/cortex/diagnostic.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::services {
namespace {

using cortex::Diagnostic;
using cortex::MakeError;

// 1-based; a node without a place in the text (an empty document) is line 1.
int Line(const YAML::Mark& mark) {
  return mark.line < 0 ? 1 : mark.line + 1;
}
int Line(const YAML::Node& node) {
  return Line(node.Mark());
}

std::string Resolve(const std::string& base, const std::string& path) {
  if (path.empty() || path.front() == '/' || base.empty()) return path;
  return base.back() == '/' ? base + path : base + "/" + path;
}

// Reads one mapping, collecting every problem with its line.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string where, const std::string& file,
            std::vector<Diagnostic>* errors, int parent_line)
      : node_(node), where_(std::move(where)), file_(file), errors_(errors) {
    line_ = node_ ? Line(node_) : parent_line;
    ok_ = node_ && node_.IsMap();
    if (!ok_) Error(line_, where_ + " is not a mapping", "keys and values");
  }

  bool ok() const { return ok_; }
  int line() const { return line_; }

  // Refuses keys outside @p known (after every Get, so all are listed).
  void OnlyKnown(const std::set<std::string>& known) {
    if (!ok_) return;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar()) {
        Error(Line(entry.first), "a key in " + where_ + " is not a string", list);
        continue;
      }
      const std::string key = entry.first.as<std::string>();
      if (known.count(key) == 0) {
        Error(Line(entry.first), "unknown key '" + key + "' in " + where_, list);
      }
    }
  }

  YAML::Node Child(const std::string& key) const { return ok_ ? node_[key] : YAML::Node(); }

  bool Has(const std::string& key) const { return ok_ && node_[key]; }

  void String(const std::string& key, std::string* out, bool required,
              const std::string& expected) {
    const YAML::Node v = Child(key);
    if (!v) {
      if (required) Error(line_, where_ + " has no " + key, key + ": " + expected);
      return;
    }
    if (!v.IsScalar() || v.as<std::string>().empty()) {
      Error(Line(v), key + " is not a string", expected);
      return;
    }
    *out = v.as<std::string>();
  }

  void Int(const std::string& key, int* out, bool required, int lo, int hi,
           const std::string& what) {
    const YAML::Node v = Child(key);
    const std::string expected =
        what + ", an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
    if (!v) {
      if (required) Error(line_, where_ + " has no " + key, key + ": " + expected);
      return;
    }
    long long value = 0;
    if (!v.IsScalar() || !ParseInt(v.as<std::string>(), &value) || value < lo || value > hi) {
      Error(Line(v), key + " is " + Text(v), expected);
      return;
    }
    *out = static_cast<int>(value);
  }

  void Number(const std::string& key, double* out, bool required, double lo, double hi,
              const std::string& what) {
    const YAML::Node v = Child(key);
    std::ostringstream e;
    e << what << ", a number in [" << lo << ", " << hi << "]";
    if (!v) {
      if (required) Error(line_, where_ + " has no " + key, key + ": " + e.str());
      return;
    }
    double value = 0.0;
    if (!v.IsScalar() || !ParseNumber(v.as<std::string>(), &value) || value < lo || value > hi) {
      Error(Line(v), key + " is " + Text(v), e.str());
      return;
    }
    *out = value;
  }

  void Bool(const std::string& key, bool* out) {
    const YAML::Node v = Child(key);
    if (!v) return;
    const std::string s = v.IsScalar() ? v.as<std::string>() : "";
    if (s == "true") {
      *out = true;
    } else if (s == "false") {
      *out = false;
    } else {
      Error(Line(v), key + " is " + Text(v), "true or false");
    }
  }

  void Pose(const std::string& key, wisdom::Pose2D* out, bool required) {
    const YAML::Node v = Child(key);
    const std::string expected = "[x, y, theta]: metres and radians in the team's field frame";
    if (!v) {
      if (required) Error(line_, where_ + " has no " + key, key + ": " + expected);
      return;
    }
    double xyz[3] = {0, 0, 0};
    bool good = v.IsSequence() && v.size() == 3;
    for (std::size_t i = 0; good && i < 3; ++i) {
      good = v[i].IsScalar() && ParseNumber(v[i].as<std::string>(), &xyz[i]);
    }
    if (!good) {
      Error(Line(v), key + " is " + Text(v), expected);
      return;
    }
    *out = {xyz[0], xyz[1], xyz[2]};
  }

  void Error(int line, const std::string& what, const std::string& expected) {
    errors_->push_back(MakeError(file_, line, what, expected));
  }

 private:
  static bool ParseInt(const std::string& s, long long* out) {
    std::istringstream in(s);
    in >> *out;
    return !in.fail() && in.eof();
  }
  static bool ParseNumber(const std::string& s, double* out) {
    std::istringstream in(s);
    in >> *out;
    return !in.fail() && in.eof() && std::isfinite(*out);
  }
  static std::string Text(const YAML::Node& v) {
    if (v.IsScalar()) return "'" + v.as<std::string>() + "'";
    if (v.IsSequence()) return "a list";
    if (v.IsMap()) return "a mapping";
    return "empty";
  }

  YAML::Node node_;
  std::string where_;
  const std::string& file_;
  std::vector<Diagnostic>* errors_;
  int line_ = 1;
  bool ok_ = false;
};

void ReadSerial(const YAML::Node& node, const std::string& name, int parent_line,
                const std::string& file, std::vector<Diagnostic>* errors, SerialDeviceConfig* out) {
  MapReader m(node, name, file, errors, parent_line);
  if (!m.ok()) return;
  m.String("port", &out->port, true, "the serial device of the board, e.g. /dev/ttyUSB0");
  m.Int("baud", &out->baud, false, 1200, 4000000, "the line's baud rate");
  m.OnlyKnown({"port", "baud"});
}

}  // namespace

RobotFile ParseRobotFile(std::string_view text, const std::string& file,
                         const std::string& base_directory) {
  std::vector<Diagnostic> errors;
  RobotFile out;
  out.path = file;
  YAML::Node doc;
  try {
    doc = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw cortex::LoadError({MakeError(file, Line(e.mark), "malformed YAML: " + e.msg,
                                       "a robot file (docs/deploy.md)")});
  }
  MapReader top(doc, "the robot file", file, &errors, 1);
  if (!top.ok()) throw cortex::LoadError(std::move(errors));

  top.String("team", &out.team, true, "the team's name, as the referee box spells it");
  if (out.team.size() > wisdom::kMaxNameLength) {
    top.Error(Line(top.Child("team")), "team is " + std::to_string(out.team.size()) + " characters",
              "a name of 1.." + std::to_string(wisdom::kMaxNameLength) + " characters");
  }
  top.Int("robot", &out.robot, true, 0, 255, "this robot's number in its team");
  top.Int("team_size", &out.team_size, false, 1, 16, "robots in the team, keeper included");
  top.Int("goalkeeper", &out.goalkeeper, false, -1, 255, "the team's keeper (-1: none)");
  // Robots are numbered 0..team_size-1 on the bus: a teammate's samples with
  // another number are dropped as not of the team (docs/comms.md).
  const std::string numbers = "0.." + std::to_string(out.team_size - 1);
  if (top.Has("robot") && out.robot >= out.team_size) {
    top.Error(
        Line(top.Child("robot")),
        "robot is " + std::to_string(out.robot) + " in a team of " + std::to_string(out.team_size),
        "a number in " + numbers + " (robots are numbered from 0; team_size counts them)");
  }
  if (out.goalkeeper >= out.team_size) {
    top.Error(Line(top.Child("goalkeeper")),
              "goalkeeper is " + std::to_string(out.goalkeeper) + " in a team of " +
                  std::to_string(out.team_size),
              "a robot number in " + numbers + ", or -1 for none");
  }
  top.Pose("start_pose", &out.start_pose, true);
  if (top.Has("nets")) {
    top.String("nets", &out.nets, false, "the folder with robot.yaml and keeper.yaml");
    out.nets = Resolve(base_directory, out.nets);
  }
  top.Number("control_hz", &out.control_hz, false, 1.0, 1000.0, "control ticks per second");
  top.Number("world_info_hz", &out.world_info_hz, false, 1.0, 1000.0,
             "WorldInfo messages per second at least");
  top.Number("report_s", &out.report_s, false, 0.0, 3600.0,
             "seconds between status lines (0: none)");
  if (top.Has("pass_choice")) {
    std::string policy;
    top.String("pass_choice", &policy, false, "model, short or long");
    if (const auto p = wisdom::ParsePassChoicePolicy(policy)) {
      out.pass_choice = *p;
    } else {
      top.Error(Line(top.Child("pass_choice")), "pass_choice is '" + policy + "'",
                "model (the GSPN's table), short or long");
    }
  }
  if (top.Has("pass_table")) {
    top.String("pass_table", &out.pass_table, false, "the pass-choice table (JSON)");
    out.pass_table = Resolve(base_directory, out.pass_table);
  }
  top.Int("static_pass_receivers", &out.static_pass_receivers, false, 1, 2,
          "receivers of our static pass: 1, or 2 for a fallback receiver");

  if (top.Has("bus")) {
    MapReader bus(top.Child("bus"), "bus", file, &errors, top.line());
    if (bus.ok()) {
      bus.Int("domain", &out.bus.domain, false, 0, 232, "the match's DDS domain");
      std::string transport = out.bus.transport;
      bus.String("transport", &transport, false, services::TransportNamesText());
      const std::vector<std::string>& transports = services::TransportNames();
      if (std::find(transports.begin(), transports.end(), transport) == transports.end()) {
        bus.Error(Line(bus.Child("transport")), "transport is '" + transport + "'",
                  services::TransportNamesText());
      }
      out.bus.transport = transport;
      const YAML::Node servers = bus.Child("discovery_server");
      if (servers) {
        std::vector<std::string> list;
        if (servers.IsScalar()) {
          list.push_back(servers.as<std::string>());
        } else if (servers.IsSequence()) {
          for (const YAML::Node& s : servers) {
            if (s.IsScalar()) list.push_back(s.as<std::string>());
          }
        }
        if (list.empty()) {
          bus.Error(Line(servers), "discovery_server names no server",
                    "host:port, or a list of them (host: a name or an IPv4 address)");
        }
        for (const std::string& s : list) {
          const auto colon = s.rfind(':');
          const std::string port = colon == std::string::npos ? "" : s.substr(colon + 1);
          const bool port_ok = !port.empty() &&
                               port.find_first_not_of("0123456789") == std::string::npos &&
                               port.size() <= 5 && std::stoi(port) >= 1 && std::stoi(port) <= 65535;
          if (colon == 0 || colon == std::string::npos || !port_ok) {
            bus.Error(Line(servers), "discovery_server '" + s + "'",
                      "host:port with a port in 1..65535 (host: a name or an IPv4 address)");
          }
        }
        std::string joined;
        for (const std::string& s : list) joined += (joined.empty() ? "" : ";") + s;
        out.bus.discovery_servers = joined;
      }
      if (bus.Has("security")) {
        bus.String("security", &out.bus.security, false,
                   "the directory deploy/security/make-pki.sh made (relative to this file)");
        out.bus.security = Resolve(base_directory, out.bus.security);
      }
      bus.String("identity", &out.bus.identity, false,
                 "a name in the security directory's identities/ (default robot-TEAM-ROBOT)");
      bus.OnlyKnown({"domain", "transport", "discovery_server", "security", "identity"});
    }
  }

  MapReader devices(top.Child("devices"), "devices", file, &errors, top.line());
  if (devices.ok()) {
    ReadSerial(devices.Child("motor_board"), "motor_board", devices.line(), file, &errors,
               &out.motor_board);
    ReadSerial(devices.Child("kicker_board"), "kicker_board", devices.line(), file, &errors,
               &out.kicker_board);
    if (devices.Has("gyro")) {
      devices.String("gyro", &out.gyro, false, "motor_board");
      if (out.gyro != "motor_board") {
        devices.Error(Line(devices.Child("gyro")), "gyro is '" + out.gyro + "'",
                      "motor_board (the rate gyro sits on the motor board, "
                      "docs/serial-protocol.md)");
      }
    }
    MapReader camera(devices.Child("camera"), "camera", file, &errors, devices.line());
    if (camera.ok()) {
      CameraConfig& c = out.camera;
      camera.String("source", &c.source, true,
                    "a V4L2 device (/dev/video0, or its number) or a video file");
      const bool device =
          c.source.rfind("/dev/", 0) == 0 ||
          (!c.source.empty() && c.source.find_first_not_of("0123456789") == std::string::npos);
      if (!device) c.source = Resolve(base_directory, c.source);
      camera.Int("width", &c.width, false, 0, 8192, "the width asked of a device [px]");
      camera.Int("height", &c.height, false, 0, 8192, "the height asked of a device [px]");
      camera.Bool("loop", &c.loop);
      camera.Number("fps", &c.fps, false, 0.0, 1000.0, "a video file's frame rate (0: its own)");
      if (camera.Has("model")) {
        MapReader model(camera.Child("model"), "camera model", file, &errors, camera.line());
        if (model.ok()) {
          atlas::PanoramicCameraParams& p = c.model;
          model.Number("height_m", &p.height, false, 0.05, 3.0,
                       "the optical centre above the floor [m]");
          model.Number("pitch_down_deg", &p.pitch_down_deg, false, 0.0, 90.0,
                       "the optical axes below horizontal [deg]");
          model.Number("horizontal_fov_deg", &p.horizontal_fov_deg, false, 10.0, 179.0,
                       "each panel's horizontal field of view [deg]");
          model.Int("panels", &p.num_panels, false, 1, 16, "panels around the robot");
          model.Int("columns", &p.columns, false, 1, 16, "panels per row of the tiled image");
          model.Int("width_px", &p.width, false, 16, 8192, "the tiled image's width [px]");
          model.Int("height_px", &p.height_px, false, 16, 8192, "the tiled image's height [px]");
          model.OnlyKnown({"height_m", "pitch_down_deg", "horizontal_fov_deg", "panels", "columns",
                           "width_px", "height_px"});
        }
      }
      camera.OnlyKnown({"source", "width", "height", "loop", "fps", "model"});
    }
    devices.OnlyKnown({"motor_board", "kicker_board", "gyro", "camera"});
  }
  top.OnlyKnown({"team", "robot", "team_size", "goalkeeper", "start_pose", "nets", "control_hz",
                 "world_info_hz", "report_s", "pass_choice", "pass_table", "static_pass_receivers",
                 "bus", "devices"});
  if (!errors.empty()) throw cortex::LoadError(std::move(errors));
  out.bus.team = out.team;
  out.bus.robot = out.robot;
  return out;
}

RobotFile ReadRobotFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw cortex::LoadError(
        {MakeError(path, 0, "cannot read the robot file", "a readable YAML file")});
  }
  std::stringstream text;
  text << in.rdbuf();
  const auto slash = path.rfind('/');
  return ParseRobotFile(text.str(), path, slash == std::string::npos ? "" : path.substr(0, slash));
}

}  // namespace petrel::services
