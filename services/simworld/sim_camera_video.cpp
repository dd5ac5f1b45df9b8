// sim-camera-video: a video file rendered by the simulator's camera model, to
// stand in for a robot's camera where the real-robot mode reads it through
// OpenCV VideoCapture (atlas::VideoCaptureCamera). See docs/sim.md.
//
//   sim-camera-video --out FILE.avi [--robot-pose x,y,theta] [--ball x,y]
//       [--obstacle x,y]... [--frames 30] [--fps 10] [--width 320 --height 240]
//
// The robot's camera rig is rendered exactly as simworld --camera rendered does
// (sim::Renderer, EGL surfaceless), converted from the renderer's RGB to the
// BGR that cv::VideoWriter takes and VideoCaptureCamera returns ("bgr8"), and
// written as MJPG in an AVI (OpenCV's own writer: no ffmpeg needed).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "petrel/services/log.h"
#include "petrel/sim/model.h"
#include "petrel/sim/renderer.h"
#include "petrel/sim/simulation.h"
#include "petrel/sim/state.h"
#include "petrel/sim/world_spec.h"

namespace petrel::simworld {
namespace {

using json = nlohmann::ordered_json;  // "event" first, as written

/// A command-line value that is not what was expected: exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// @p text as @p n comma-separated finite numbers, else a UsageError naming
// @p option and @p expected.
std::vector<double> ParseNumbers(const std::string& option, const std::string& text, std::size_t n,
                                 const std::string& expected) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || errno != 0 || !std::isfinite(v)) {
      out.clear();
      break;
    }
    out.push_back(v);
  }
  if (out.size() != n || text.empty() || text.back() == ',') {
    throw UsageError(option + " '" + text + "': expected " + expected);
  }
  return out;
}

struct Options {
  std::string out;
  wisdom::Pose2D robot;
  wisdom::Vec2 ball{1.5, 0.0};
  std::vector<wisdom::Vec2> obstacles;
  int frames = 30;
  double fps = 10.0;
  int width = 320;
  int height = 240;
  std::uint64_t seed = 1;
};

// The world of @p o: our robot (cyan 0), the obstacles as the other team, the
// ball. @throws UsageError if something is off the floor or bodies overlap
// (MuJoCo would push them apart while stepping and the camera would move).
sim::WorldSpec SpecOf(const Options& o) {
  sim::WorldSpec spec = sim::WorldSpec::Match(0);
  spec.teams[0].start_poses = {o.robot};
  if (o.obstacles.size() > 5) {
    throw UsageError("--obstacle given " + std::to_string(o.obstacles.size()) +
                     " times: expected at most 5 (one team of robots)");
  }
  for (const wisdom::Vec2& p : o.obstacles) spec.teams[1].start_poses.push_back({p.x, p.y, 0.0});
  if (o.obstacles.empty()) spec.teams.pop_back();
  spec.ball_start = o.ball;
  spec.seed = o.seed;
  spec.robot.camera.width = o.width;
  spec.robot.camera.height_px = o.height;
  spec.render_support = true;

  const wisdom::FieldGeometry& f = spec.field;
  const double r = spec.robot.body_radius;
  const std::string floor =
      "expected a point on the floor, |x| <= " + std::to_string(f.half_length() + f.run_off) +
      " and |y| <= " + std::to_string(f.half_width() + f.run_off) + " m";
  auto check_floor = [&](const std::string& what, const wisdom::Vec2& p) {
    if (!f.InField(p, f.run_off)) throw UsageError(what + " is off the floor: " + floor);
  };
  check_floor("--robot-pose", o.robot.position());
  check_floor("--ball", o.ball);
  if (wisdom::Distance(o.ball, o.robot.position()) < r + spec.ball.radius) {
    throw UsageError("--ball is inside the robot: expected at least " +
                     std::to_string(r + spec.ball.radius) + " m from --robot-pose");
  }
  for (std::size_t i = 0; i < o.obstacles.size(); ++i) {
    const std::string what = "--obstacle " + std::to_string(i + 1);
    check_floor(what, o.obstacles[i]);
    if (wisdom::Distance(o.obstacles[i], o.robot.position()) < 2 * r ||
        wisdom::Distance(o.obstacles[i], o.ball) < r + spec.ball.radius) {
      throw UsageError(what + " overlaps the robot or the ball: expected its centre at least " +
                       std::to_string(2 * r) + " m from the robot and " +
                       std::to_string(r + spec.ball.radius) + " m from the ball");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (wisdom::Distance(o.obstacles[i], o.obstacles[j]) < 2 * r) {
        throw UsageError(what + " overlaps --obstacle " + std::to_string(j + 1) +
                         ": expected centres at least " + std::to_string(2 * r) + " m apart");
      }
    }
  }
  return spec;
}

Options Parse(int argc, char** argv, bool* help_only) {
  CLI::App app{
      "sim-camera-video: render a robot's camera in the simulated world into an MJPG AVI "
      "(for atlas::VideoCaptureCamera); one JSON line on stdout"};
  petrel::services::AddLogOptions(&app);
  Options o;
  std::string robot = "0,0,0", ball = "1.5,0", fps = "10";
  std::vector<std::string> obstacles;
  app.add_option("--out", o.out, "the video file to write (.avi)")->type_name("FILE.avi");
  app.add_option("--robot-pose", robot, "the camera robot, field frame [m, m, rad] (default 0,0,0)")
      ->type_name("X,Y,THETA");
  app.add_option("--ball", ball, "the ball, field frame [m] (default 1.5,0)")->type_name("X,Y");
  app.add_option("--obstacle", obstacles, "another robot at x,y (repeatable, at most 5)")
      ->type_name("X,Y");
  app.add_option("--frames", o.frames, "frames to write (default 30)")->type_name("N");
  app.add_option("--fps", fps,
                 "frame rate of the video; the world steps 1/fps between frames "
                 "(default 10, simworld's rendered rate)")
      ->type_name("HZ");
  app.add_option("--width", o.width, "image width, all panels (default 320)")->type_name("PX");
  app.add_option("--height", o.height, "image height, all panels (default 240)")->type_name("PX");
  app.add_option("--seed", o.seed, "seed of the world's noise (default 1)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    app.exit(e);
    *help_only = true;
    return o;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  if (o.out.empty()) throw UsageError("--out: expected the path of the video file to write");
  if (o.out.size() < 5 || o.out.compare(o.out.size() - 4, 4, ".avi") != 0) {
    throw UsageError("--out '" + o.out + "': expected a path ending in .avi (MJPG in AVI)");
  }
  const auto p = ParseNumbers("--robot-pose", robot, 3,
                              "x,y,theta: three numbers, metres and radians (e.g. -3,0.5,0.4)");
  o.robot = {p[0], p[1], p[2]};
  const auto b = ParseNumbers("--ball", ball, 2, "x,y: two numbers in metres (e.g. -1.5,1)");
  o.ball = {b[0], b[1]};
  for (const std::string& s : obstacles) {
    const auto q = ParseNumbers("--obstacle", s, 2, "x,y: two numbers in metres (e.g. 0,2)");
    o.obstacles.push_back({q[0], q[1]});
  }
  if (o.frames < 1) {
    throw UsageError("--frames " + std::to_string(o.frames) + ": expected at least 1");
  }
  o.fps = ParseNumbers("--fps", fps, 1, "a frame rate in Hz, > 0 and <= 1000")[0];
  if (!(o.fps > 0.0 && o.fps <= 1000.0)) {
    throw UsageError("--fps '" + fps + "': expected a frame rate in Hz, > 0 and <= 1000");
  }
  if (o.width < 64 || o.height < 64 || o.width % 2 != 0 || o.height % 2 != 0) {
    throw UsageError("--width " + std::to_string(o.width) + " --height " +
                     std::to_string(o.height) +
                     ": expected even sizes of at least 64 px (2 x 2 panels)");
  }
  return o;
}

// Six decimals: micrometres and microradians, short lines.
double Round(double v) {
  return std::round(v * 1e6) / 1e6;
}

int Run(const Options& o) {
  const sim::WorldSpec spec = SpecOf(o);
  const auto model = sim::Model::Create(spec);
  sim::State state(*model);
  sim::Renderer renderer(*model);
  const int robot = model->FindRobot("cyan", 0);
  const sim::CameraRigSpec& rig = spec.robot.camera;

  cv::VideoWriter writer;
  writer.open(o.out, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), o.fps,
              cv::Size(rig.width, rig.height_px), true);
  if (!writer.isOpened()) {
    throw std::runtime_error("cannot open " + o.out + " for writing (MJPG in AVI)");
  }
  writer.set(cv::VIDEOWRITER_PROP_QUALITY, 95);  // vision sees colours: little JPEG loss

  // Nothing is commanded, so nothing moves; the world still steps between
  // frames (the ball settles on the floor as it would in simworld).
  const int steps_per_frame =
      std::max(1, static_cast<int>(std::lround(1.0 / o.fps / spec.timestep)));
  sim::Image image;
  cv::Mat bgr;
  for (int i = 0; i < o.frames; ++i) {
    renderer.RenderRobotCamera(*model, robot, &state, &image);
    // The renderer gives RGB, top row first; VideoWriter takes BGR.
    const cv::Mat rgb(image.height, image.width, CV_8UC3, image.rgb.data());
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    writer.write(bgr);
    for (int s = 0; s < steps_per_frame; ++s) sim::Step(*model, &state);
  }
  writer.release();

  // Where the ball is as the camera saw it, for whoever checks a detector.
  const sim::RobotTruth rt = sim::GetRobotTruth(*model, state, robot);
  const sim::BallTruth bt = sim::GetBallTruth(*model, state);
  const double dx = bt.position[0] - rt.pose.x, dy = bt.position[1] - rt.pose.y;
  json obstacles = json::array();
  for (const wisdom::Vec2& p : o.obstacles) obstacles.push_back({Round(p.x), Round(p.y)});
  std::cout << json{{"event", "summary"},
                    {"file", o.out},
                    {"frames", o.frames},
                    {"fps", o.fps},
                    {"width", rig.width},
                    {"height", rig.height_px},
                    {"codec", "MJPG"},
                    {"pixels", "bgr8"},
                    {"robot_pose", {Round(rt.pose.x), Round(rt.pose.y), Round(rt.pose.theta)}},
                    {"ball", {Round(bt.position[0]), Round(bt.position[1])}},
                    {"obstacles", obstacles},
                    {"ball_range_m", Round(std::hypot(dx, dy))},
                    {"ball_bearing_rad",
                     Round(wisdom::WrapAngle(std::atan2(dy, dx) - rt.pose.theta))},
                    {"camera",
                     {{"height", rig.height},
                      {"pitch_down_deg", rig.pitch_down_deg},
                      {"horizontal_fov_deg", rig.horizontal_fov_deg},
                      {"num_panels", rig.num_panels},
                      {"columns", rig.columns}}}}
                   .dump()
            << std::endl;
  return 0;
}

}  // namespace
}  // namespace petrel::simworld

int main(int argc, char** argv) {
  using namespace petrel::simworld;
  petrel::services::InitLogging("sim-camera-video");
  Options options;
  try {
    bool help_only = false;
    options = Parse(argc, argv, &help_only);
    if (help_only) return 0;
    SpecOf(options);  // refuse a bad scene before building anything
  } catch (const UsageError& e) {
    spdlog::error("{} (see --help)", e.what());
    return 2;
  }
  try {
    return Run(options);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
