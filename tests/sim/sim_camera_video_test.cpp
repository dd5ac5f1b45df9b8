// sim-camera-video: a video rendered by the simulator's camera model, read back
// as the real-robot mode reads its camera (atlas::VideoCaptureCamera) and
// seen by atlas vision: the ball (and an obstacle) where the poses put them,
// within the bounds tests/sim/vision_test.cpp holds vision to on raw frames.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "petrel/atlas/camera_model.h"
#include "petrel/atlas/video_capture_camera.h"
#include "petrel/atlas/vision.h"
#include "petrel/sim/renderer.h"
#include "petrel/sim/simulation.h"
#include "petrel/sim/world_spec.h"
#include "petrel/testing/subprocess.h"
#include "sim_to_atlas.h"

namespace petrel::simworld {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using ::testing::HasSubstr;
using wisdom::Pose2D;
using wisdom::Vec2;

struct ToolRun {
  std::optional<int> code;
  std::vector<std::string> lines;
};

ToolRun RunTool(const std::string& args) {
  testing::Subprocess p(
      {"/bin/sh", "-c", "exec " + testing::BinPath("sim-camera-video") + " " + args + " 2>&1"});
  while (p.ReadLine(milliseconds(60000))) {
  }
  ToolRun r;
  r.code = p.Wait(milliseconds(10000));
  r.lines = p.lines();
  return r;
}

std::string TempVideo(const std::string& name) {
  return ::testing::TempDir() + "petrel_" + name + "_" + std::to_string(getpid()) + ".avi";
}

// Range and bearing of @p p from @p robot (robot frame).
std::pair<double, double> Polar(const Pose2D& robot, const Vec2& p) {
  const double dx = p.x - robot.x, dy = p.y - robot.y;
  return {std::hypot(dx, dy), wisdom::WrapAngle(std::atan2(dy, dx) - robot.theta)};
}

TEST(SimCameraVideoTest, VisionFindsTheBallAndTheObstacleInTheVideo) {
  const Pose2D robot{-3.0, 0.5, 0.4};
  const Vec2 ball{-1.4, 1.6};      // ~1.9 m at ~0.2 rad
  const Vec2 obstacle{-4.5, 2.5};  // ~2.5 m behind on the left
  const std::string path = TempVideo("camera_video");
  const ToolRun run = RunTool("--out " + path + " --robot-pose -3,0.5,0.4 --ball -1.4,1.6 " +
                              "--obstacle -4.5,2.5 --frames 5 --fps 10");
  ASSERT_EQ(run.code, 0) << (run.lines.empty() ? "" : run.lines.back());
  ASSERT_EQ(run.lines.size(), 1u);
  const json summary = json::parse(run.lines[0]);
  EXPECT_EQ(summary["frames"], 5);
  EXPECT_EQ(summary["width"], 320);
  EXPECT_EQ(summary["height"], 240);
  EXPECT_EQ(summary["pixels"], "bgr8");
  EXPECT_EQ(summary["file"], path);
  const auto [range, bearing] = Polar(robot, ball);
  EXPECT_NEAR(summary["ball_range_m"].get<double>(), range, 0.01);
  EXPECT_NEAR(summary["ball_bearing_rad"].get<double>(), bearing, 0.01);
  const sim::CameraRigSpec rig;
  EXPECT_EQ(summary["camera"]["pitch_down_deg"], rig.pitch_down_deg);
  EXPECT_EQ(summary["camera"]["num_panels"], rig.num_panels);

  wisdom::ManualClock clock(wisdom::Seconds(1.0));
  atlas::VideoCaptureCamera camera(path, clock);
  atlas::Vision vision(std::make_shared<atlas::PanoramicCameraModel>(CameraParamsOf(rig)));
  const auto [obstacle_range, obstacle_bearing] = Polar(robot, obstacle);
  int frames = 0;
  while (auto f = camera.Grab()) {
    ++frames;
    SCOPED_TRACE(::testing::Message() << "frame " << frames);
    ASSERT_EQ(f->encoding, "bgr8");
    int balls = 0, obstacles = 0;
    for (const wisdom::Detection& d : vision.Detect(*f).detections) {
      if (d.kind == wisdom::DetectionKind::kBall) {
        ++balls;
        // vision_test's bounds for a ball within 2 m.
        EXPECT_NEAR(wisdom::WrapAngle(d.bearing_rad - bearing), 0.0, 0.01);
        EXPECT_NEAR(d.range_m, range, 0.03 + 0.02 * range);
      } else if (d.kind == wisdom::DetectionKind::kObstacle) {
        ++obstacles;
        EXPECT_NEAR(wisdom::WrapAngle(d.bearing_rad - obstacle_bearing), 0.0, 0.05);
        EXPECT_NEAR(d.range_m, obstacle_range, 0.05 + 0.05 * obstacle_range);
      }
    }
    EXPECT_EQ(balls, 1);
    EXPECT_EQ(obstacles, 1);
  }
  EXPECT_EQ(frames, 5);
  std::remove(path.c_str());
}

TEST(SimCameraVideoTest, FramesAreTheRenderedImageInBgrOrder) {
  const std::string path = TempVideo("camera_video_pixels");
  const ToolRun run =
      RunTool("--out " + path + " --robot-pose 2,-1,-2.5 --ball 0.8,-2.2 --frames 1");
  ASSERT_EQ(run.code, 0) << (run.lines.empty() ? "" : run.lines.back());

  // The same scene rendered here, in the renderer's RGB.
  sim::WorldSpec spec = sim::WorldSpec::Match(0);
  spec.teams[0].start_poses = {{2.0, -1.0, -2.5}};
  spec.teams.pop_back();
  spec.ball_start = {0.8, -2.2};
  const auto model = sim::Model::Create(spec);
  sim::State state(*model);
  sim::Renderer renderer(*model);
  sim::Image image;
  renderer.RenderRobotCamera(*model, 0, &state, &image);

  wisdom::ManualClock clock;
  atlas::VideoCaptureCamera camera(path, clock);
  const auto f = camera.Grab();
  ASSERT_TRUE(f);
  ASSERT_EQ(f->width, image.width);
  ASSERT_EQ(f->height, image.height);
  ASSERT_EQ(f->data.size(), image.rgb.size());
  // Mean absolute difference per channel, in BGR order and (for contrast) as if RGB.
  double bgr_err = 0.0, rgb_err = 0.0;
  for (std::size_t p = 0; p < image.rgb.size(); p += 3) {
    for (std::size_t c = 0; c < 3; ++c) {
      bgr_err += std::abs(f->data[p + 2 - c] - image.rgb[p + c]);
      rgb_err += std::abs(f->data[p + c] - image.rgb[p + c]);
    }
  }
  bgr_err /= static_cast<double>(image.rgb.size());
  rgb_err /= static_cast<double>(image.rgb.size());
  std::printf("sim-camera-video: mean abs pixel error %.2f (channels swapped: %.2f)\n", bgr_err,
              rgb_err);
  EXPECT_LT(bgr_err, 4.0);  // JPEG at quality 95
  EXPECT_GT(rgb_err, 2.0 * bgr_err);
  std::remove(path.c_str());
}

TEST(SimCameraVideoTest, BadOptionsAreNamedWithExitCode2) {
  const std::pair<std::string, std::string> cases[] = {
      {"--ball 1,1", "--out: expected the path of the video file to write"},
      {"--out x.mp4", "--out 'x.mp4': expected a path ending in .avi"},
      {"--out x.avi --robot-pose 1,2", "--robot-pose '1,2': expected x,y,theta"},
      {"--out x.avi --ball 0.1,0", "--ball is inside the robot"},
      {"--out x.avi --ball 30,0", "--ball is off the floor"},
      {"--out x.avi --obstacle 0.3,0.1", "--obstacle 1 overlaps the robot or the ball"},
      {"--out x.avi --frames 0", "--frames 0: expected at least 1"},
      {"--out x.avi --fps -1", "--fps '-1': expected a frame rate"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(args);
    const ToolRun run = RunTool(args);
    EXPECT_EQ(run.code, 2);
    ASSERT_EQ(run.lines.size(), 1u);
    EXPECT_THAT(run.lines[0], HasSubstr(message));
  }
}

}  // namespace
}  // namespace petrel::simworld
