// Vision on real rendered frames (EGL surfaceless, llvmpipe): the ball and
// robots detected within stated bearing and distance bounds, the range
// calibration fitted against ground truth, and a robot that localizes and
// tracks the ball with the rendered camera.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "petrel/sim/renderer.h"
#include "sim_fixture.h"

namespace petrel::simworld {
namespace {

using testing::World;
using wisdom::Pose2D;
using wisdom::Vec2;

// The bounds this test holds vision to (docs/atlas.md, "Vision").
struct Bound {
  double max_range;  // for balls up to this range [m]
  double bearing;    // |bearing error| <= [rad]
  double range_abs;  // |range error| <= range_abs + range_rel * range [m]
  double range_rel;
};
constexpr Bound kBallBounds[] = {{2.0, 0.01, 0.03, 0.02}, {5.0, 0.01, 0.03, 0.03}};

struct Sample {
  double range, bearing, measured_range, measured_bearing;
};

// Renders the robot's camera with the ball at each (range, bearing) and runs vision.
std::vector<Sample> BallSamples(const atlas::VisionParams& params, bool* all_seen_within_4m) {
  const Pose2D robot{-3.0, 0.5, 0.4};
  sim::WorldSpec spec;
  sim::TeamSpec team;
  team.name = "cyan";
  team.start_poses = {robot};
  spec.teams = {team};
  const auto model = sim::Model::Create(spec);
  sim::State state(*model);
  sim::Renderer renderer(*model);
  atlas::Vision vision(
      std::make_shared<atlas::PanoramicCameraModel>(CameraParamsOf(spec.robot.camera)), params);
  std::vector<Sample> out;
  *all_seen_within_4m = true;
  for (const double r : {0.6, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0}) {
    for (const double b : {0.0, 0.45, 0.8, 1.3, 2.0, 2.7, -0.35, -0.8, -1.6, -2.4}) {
      const double a = robot.theta + b;
      sim::PlaceBall(*model, {robot.x + r * std::cos(a), robot.y + r * std::sin(a)}, {}, &state);
      sim::Image img;
      renderer.RenderRobotCamera(*model, 0, &state, &img);
      wisdom::CameraFrame f;
      f.width = img.width;
      f.height = img.height;
      f.data = std::move(img.rgb);
      const wisdom::CameraDetections d = vision.Detect(f);
      bool seen = false;
      for (const wisdom::Detection& x : d.detections) {
        if (x.kind != wisdom::DetectionKind::kBall) continue;
        out.push_back({r, b, x.range_m, x.bearing_rad});
        seen = true;
      }
      if (!seen && r <= 4.0) *all_seen_within_4m = false;
    }
  }
  return out;
}

TEST(VisionTest, DetectsTheBallInRenderedFramesWithinBounds) {
  bool all_seen = false;
  const std::vector<Sample> samples = BallSamples(atlas::VisionParams{}, &all_seen);
  EXPECT_TRUE(all_seen) << "a ball within 4 m was not detected";
  EXPECT_GE(samples.size(), 75u);  // of 80 placements
  double worst_bearing = 0.0, worst_range_rel = 0.0;
  for (const Sample& s : samples) {
    SCOPED_TRACE(::testing::Message() << "ball at range " << s.range << " bearing " << s.bearing);
    const Bound& k = s.range <= kBallBounds[0].max_range ? kBallBounds[0] : kBallBounds[1];
    const double eb = std::abs(wisdom::WrapAngle(s.measured_bearing - s.bearing));
    const double er = std::abs(s.measured_range - s.range);
    EXPECT_LE(eb, k.bearing);
    EXPECT_LE(er, k.range_abs + k.range_rel * s.range);
    worst_bearing = std::max(worst_bearing, eb);
    worst_range_rel = std::max(worst_range_rel, er / s.range);
  }
  std::printf("vision: %zu balls, worst bearing error %.4f rad, worst range error %.1f %%\n",
              samples.size(), worst_bearing, 100.0 * worst_range_rel);
  // Per range: mean and worst absolute errors (docs/measurements-sim.md).
  for (const double r : {0.6, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0}) {
    double sb = 0, mb = 0, sr = 0, mr = 0;
    int n = 0;
    for (const Sample& s : samples) {
      if (s.range != r) continue;
      const double eb = std::abs(wisdom::WrapAngle(s.measured_bearing - s.bearing));
      const double er = s.measured_range - s.range;
      sb += eb;
      mb = std::max(mb, eb);
      sr += er;
      mr = std::max(mr, std::abs(er));
      ++n;
    }
    std::printf(
        "vision: range %.1f m: %d/10 seen, bearing err mean %.4f max %.4f rad, range "
        "err mean %+.3f max %.3f m\n",
        r, n, n ? sb / n : 0.0, mb, n ? sr / n : 0.0, mr);
  }
}

TEST(VisionTest, RangeCalibrationIsFittedAgainstGroundTruth) {
  atlas::VisionParams raw;
  raw.calibration = {};
  bool all_seen = false;
  const std::vector<Sample> samples = BallSamples(raw, &all_seen);
  std::vector<atlas::RangeSample> fit_set;
  for (const Sample& s : samples) fit_set.push_back({s.measured_range, s.range});
  const atlas::LinearRangeCorrection fit = atlas::LinearRangeCorrection::Fit(fit_set);
  std::printf("vision: fitted ball range correction: scale %.4f offset %.4f m\n", fit.scale,
              fit.offset);
  // The defaults vision ships with are this fit (rounded).
  const atlas::LinearRangeCorrection shipped = atlas::VisionParams::DefaultCalibration().ball;
  EXPECT_NEAR(shipped.scale, fit.scale, 0.01);
  EXPECT_NEAR(shipped.offset, fit.offset, 0.02);
  // After the correction the bias is gone.
  double bias = 0.0;
  for (const Sample& s : samples) bias += fit.Apply(s.measured_range) - s.range;
  EXPECT_LT(std::abs(bias / static_cast<double>(samples.size())), 0.01);
}

TEST(VisionTest, DetectsRobotsInRenderedFrames) {
  const Pose2D robot{-3.0, 0.5, 0.4};
  sim::WorldSpec spec;
  sim::TeamSpec team;
  team.name = "cyan";
  team.start_poses = {robot, {0.0, 0.0, 0.0}};
  spec.teams = {team};
  spec.ball_start = {8.0, 5.0};
  const auto model = sim::Model::Create(spec);
  sim::State state(*model);
  sim::Renderer renderer(*model);
  atlas::Vision vision(
      std::make_shared<atlas::PanoramicCameraModel>(CameraParamsOf(spec.robot.camera)));
  for (const double r : {1.0, 2.0, 3.0, 4.5}) {
    for (const double b : {0.0, 1.0, 2.5, -1.8}) {
      SCOPED_TRACE(::testing::Message() << "robot at range " << r << " bearing " << b);
      const double a = robot.theta + b;
      sim::PlaceRobot(*model, 1, {robot.x + r * std::cos(a), robot.y + r * std::sin(a), 0.3},
                      &state);
      sim::Image img;
      renderer.RenderRobotCamera(*model, 0, &state, &img);
      wisdom::CameraFrame f;
      f.width = img.width;
      f.height = img.height;
      f.data = std::move(img.rgb);
      int found = 0;
      for (const wisdom::Detection& x : vision.Detect(f).detections) {
        if (x.kind != wisdom::DetectionKind::kObstacle) continue;
        ++found;
        EXPECT_NEAR(wisdom::WrapAngle(x.bearing_rad - b), 0.0, 0.05);
        EXPECT_NEAR(x.range_m, r, 0.05 + 0.05 * r);
      }
      EXPECT_EQ(found, 1);
    }
  }
}

TEST(VisionTest, RobotLocalizesAndTracksTheBallWithTheRenderedCamera) {
  LockstepHarness h(World(119, {{-5.0, -2.0, 0.0}}, {-3.0, -1.0}, CameraMode::kRendered));
  robot::Robot& robot = h.robot(0);
  const atlas::Body& r = robot.body();
  robot.Command("Move2Pose", {{"x", -1.0}, {"y", 1.5}, {"theta", 1.0}, {"max_speed", 2.0}});
  double worst = 0.0;
  int corrected = 0;
  for (int i = 0; i < 400; ++i) {  // 8 s
    h.Advance(0.02);
    worst = std::max(worst, wisdom::Distance(r.pose().position(), h.TruePose(0).position()));
    corrected += r.last_line_points() > 0;
  }
  EXPECT_GT(corrected, 50);  // line points from most of the 80 frames
  EXPECT_LT(worst, 0.15);
  EXPECT_LT(std::abs(wisdom::WrapAngle(r.pose().theta - h.TruePose(0).theta)), 0.05);
  const wisdom::BallEstimate b = r.ball_filter().Estimate(wisdom::Seconds(h.world().time()));
  EXPECT_TRUE(b.visible);
  EXPECT_LT(wisdom::Distance(b.position, h.TrueBall(0)), 0.2);
}

}  // namespace
}  // namespace petrel::simworld
