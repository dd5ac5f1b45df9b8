// Tests for atlas/src/{odometry,self_localization,field_line_model,ball_filter,
// cooperative_ball}.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "petrel/atlas/ball_filter.h"
#include "petrel/atlas/cooperative_ball.h"
#include "petrel/atlas/field_line_model.h"
#include "petrel/atlas/odometry.h"
#include "petrel/atlas/self_localization.h"

namespace petrel::atlas {
namespace {

constexpr double kPi = 3.14159265358979323846;
using wisdom::Pose2D;
using wisdom::Seconds;

// Encoder samples of a base driving twist @p t for @p seconds at 100 Hz.
struct Drive {
  OmniKinematics kin;
  OdometryParams params;
  Eigen::Vector3d wheel_angle = Eigen::Vector3d::Zero();
  double time = 0.0;
  std::vector<EncoderSample> enc;
  std::vector<GyroSample> gyro;
  void Run(const BodyTwist& t, double seconds, double gyro_bias = 0.0) {
    const double dt = 0.01;
    for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) {
      time += dt;
      wheel_angle += kin.WheelSpeeds(t) * dt;
      EncoderSample e;
      e.stamp = Seconds(time);
      for (int w = 0; w < 3; ++w) {
        e.ticks[static_cast<std::size_t>(w)] =
            static_cast<std::int64_t>(std::floor(wheel_angle[w] * params.ticks_per_wheel_rad));
      }
      enc.push_back(e);
      gyro.push_back({Seconds(time), t.wz + gyro_bias});
    }
  }
};

TEST(OdometryTest, IntegratesACircle) {
  Drive drive;
  drive.Run({0.0, 0.0, 0.0}, 0.1);
  drive.Run({1.0, 0.0, 0.5}, 2.0 * kPi / 0.5);  // one full circle of radius 2 m
  Odometry dut;
  std::vector<OdometryIncrement> inc;
  dut.Update(drive.gyro, drive.enc, &inc);
  EXPECT_EQ(inc.size(), drive.enc.size() - 1);
  EXPECT_NEAR(dut.pose().x, 0.0, 0.03);
  EXPECT_NEAR(dut.pose().y, 0.0, 0.03);
  EXPECT_NEAR(dut.pose().theta, 0.0, 0.01);
  EXPECT_NEAR(dut.twist().vx, 1.0, 0.01);
  EXPECT_NEAR(dut.twist().wz, 0.5, 0.01);
}

TEST(OdometryTest, LearnsTheGyroBiasAtAStandstill) {
  Drive drive;
  drive.Run({0.0, 0.0, 0.0}, 3.0, 0.02);
  drive.Run({0.0, 0.0, 1.0}, kPi, 0.02);  // half a turn
  Odometry dut;
  std::vector<OdometryIncrement> inc;
  dut.Update(drive.gyro, drive.enc, &inc);
  EXPECT_NEAR(dut.gyro_bias(), 0.02, 1e-3);
  EXPECT_NEAR(std::abs(dut.pose().theta), kPi, 0.01);
}

// Line points seen from @p truth: where 72 radial rays cross the markings within 5 m.
std::vector<wisdom::Detection> LinePoints(const FieldLineModel& model, const Pose2D& truth,
                                          std::mt19937_64* rng, double noise) {
  std::normal_distribution<double> n(0.0, noise);
  std::vector<wisdom::Detection> out;
  for (int k = 0; k < 72; ++k) {
    const double b = 2.0 * kPi * k / 72;
    for (double r = 0.3; r < 5.0; r += 0.01) {
      const Eigen::Vector2d p(truth.x + r * std::cos(truth.theta + b),
                              truth.y + r * std::sin(truth.theta + b));
      if (model.Distance(p) < 0.005) {
        wisdom::Detection d;
        d.kind = wisdom::DetectionKind::kLinePoint;
        d.range_m = r + n(*rng);
        d.bearing_rad = b;
        out.push_back(d);
        r += 0.2;
      }
    }
  }
  return out;
}

TEST(FieldLineModelTest, DistancesToLinesAndArcs) {
  const FieldLineModel dut(wisdom::FieldGeometry{});
  Eigen::Vector2d g;
  EXPECT_NEAR(dut.Distance({0.5, 3.0}, &g), 0.5, 1e-12);  // halfway line
  EXPECT_NEAR(g.x(), 1.0, 1e-12);
  EXPECT_NEAR(dut.Distance({1.0, 0.0}), 1.0, 1e-12);   // centre circle (r = 2) and halfway line
  EXPECT_NEAR(dut.Distance({-2.5, 0.0}), 0.5, 1e-12);  // centre circle from outside
  // The corner arc (r = 0.75 around (-9, -6)) passes closer than both lines.
  EXPECT_NEAR(dut.Distance({-8.5, -5.5}), 0.75 - std::hypot(0.5, 0.5), 1e-9);
}

// The grid of candidate lines gives the distance to the nearest of all lines,
// everywhere: in the field, the run-off and beyond (seeded random points).
TEST(FieldLineModelTest, TheCandidateGridIsExact) {
  const wisdom::FieldGeometry field;
  const FieldLineModel dut(field);
  const wisdom::FieldMarkings& m = dut.markings();
  auto brute = [&](const Eigen::Vector2d& p) {
    double best = 1e9;
    for (const wisdom::LineSegment& s : m.segments) {
      const Eigen::Vector2d a(s.a.x, s.a.y), b(s.b.x, s.b.y), e = b - a;
      const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p - (a + t * e)).norm());
    }
    for (const wisdom::LineArc& arc : m.arcs) {
      const Eigen::Vector2d c(arc.centre.x, arc.centre.y);
      double ang = std::atan2(p.y() - c.y(), p.x() - c.x());
      while (ang < arc.start_angle) ang += 2.0 * 3.14159265358979323846;
      if (ang <= arc.end_angle) {
        best = std::min(best, std::abs((p - c).norm() - arc.radius));
      } else {
        for (const double end : {arc.start_angle, arc.end_angle}) {
          best = std::min(
              best, (p - (c + arc.radius * Eigen::Vector2d(std::cos(end), std::sin(end)))).norm());
        }
      }
    }
    return best;
  };
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-field.half_length() - 3.0, field.half_length() + 3.0);
  std::uniform_real_distribution<double> y(-field.half_width() - 3.0, field.half_width() + 3.0);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d p(x(rng), y(rng));
    ASSERT_NEAR(dut.Distance(p), brute(p), 1e-9) << p.transpose();
  }
}

TEST(SelfLocalizationTest, ConvergesFromAnOffsetStart) {
  const wisdom::FieldGeometry field;
  const FieldLineModel model(field);
  std::mt19937_64 rng(3);
  const Pose2D truth{-5.3, 2.1, 0.4};
  SelfLocalization dut(field);
  dut.Reset({-5.0, 1.9, 0.5}, 0.4, 0.15);
  for (int i = 0; i < 10; ++i) {
    EXPECT_GT(dut.Correct(LinePoints(model, truth, &rng, 0.03)), 6);
  }
  EXPECT_NEAR(dut.pose().x, truth.x, 0.03);
  EXPECT_NEAR(dut.pose().y, truth.y, 0.03);
  EXPECT_NEAR(dut.pose().theta, truth.theta, 0.01);
  EXPECT_LT(dut.covariance()(0, 0), 0.01);
  EXPECT_LT(dut.last_residual(), 0.05);
}

TEST(SelfLocalizationTest, TracksWhileDriving) {
  const wisdom::FieldGeometry field;
  const FieldLineModel model(field);
  std::mt19937_64 rng(5);
  SelfLocalization dut(field);
  Pose2D truth{-6.0, -3.0, 0.0};
  dut.Reset(truth);
  // Odometry that over-reads by 5 %: the line points pull it back.
  for (int i = 0; i < 300; ++i) {
    const double step = 0.02;
    truth.x += step * std::cos(truth.theta);
    truth.y += step * std::sin(truth.theta);
    truth.theta = wisdom::WrapAngle(truth.theta + 0.004);
    dut.Predict({Seconds(0.01 * i), 0.01, 1.05 * step, 0.0, 0.0042});
    if (i % 3 == 0) dut.Correct(LinePoints(model, truth, &rng, 0.03));
  }
  EXPECT_NEAR(dut.pose().x, truth.x, 0.08);
  EXPECT_NEAR(dut.pose().y, truth.y, 0.08);
  EXPECT_NEAR(wisdom::WrapAngle(dut.pose().theta - truth.theta), 0.0, 0.03);
}

TEST(SelfLocalizationTest, FewPointsDoNotCorrect) {
  SelfLocalization dut(wisdom::FieldGeometry{});
  dut.Reset({1.0, 1.0, 0.0});
  std::vector<wisdom::Detection> two(2);
  for (auto& d : two) d.kind = wisdom::DetectionKind::kLinePoint;
  EXPECT_EQ(dut.Correct(two), 0);
  EXPECT_EQ(dut.pose(), (Pose2D{1.0, 1.0, 0.0}));
}

wisdom::Detection BallSeenFrom(const Pose2D& robot, double x, double y, std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  wisdom::Detection d;
  d.kind = wisdom::DetectionKind::kBall;
  const double r = std::hypot(x - robot.x, y - robot.y);
  d.range_m = r + (0.02 + 0.02 * r) * n(*rng);
  d.bearing_rad = std::atan2(y - robot.y, x - robot.x) - robot.theta + 0.015 * n(*rng);
  d.confidence = 1.0;
  return d;
}

TEST(BallFilterTest, TracksARollingBall) {
  BallFilter dut;
  std::mt19937_64 rng(11);
  const Pose2D robot{0.0, 0.0, 0.3};
  const Eigen::Matrix3d pose_cov = Eigen::Matrix3d::Identity() * 1e-4;
  double x = 3.0, y = -1.0, vx = -1.5, vy = 0.8;
  for (int i = 0; i < 60; ++i) {  // 2 s at 30 Hz
    const double dt = 1.0 / 30;
    const double speed = std::hypot(vx, vy);
    x += vx * dt;
    y += vy * dt;
    const double k = std::max(0.0, speed - 0.4 * dt) / speed;
    vx *= k;
    vy *= k;
    ASSERT_TRUE(dut.Update(BallSeenFrom(robot, x, y, &rng), robot, pose_cov, Seconds(i * dt)));
  }
  EXPECT_NEAR(dut.state()[0], x, 0.06);
  EXPECT_NEAR(dut.state()[1], y, 0.06);
  EXPECT_NEAR(dut.state()[2], vx, 0.15);
  EXPECT_NEAR(dut.state()[3], vy, 0.15);
  const wisdom::BallEstimate e = dut.Estimate(Seconds(2.0));
  EXPECT_TRUE(e.visible);
  EXPECT_GT(e.confidence, 0.5);
  // Unseen for a while: confidence fades, the prediction keeps rolling and stops.
  const wisdom::BallEstimate late = dut.Estimate(Seconds(4.5));
  EXPECT_FALSE(late.visible);
  EXPECT_LT(late.confidence, e.confidence);
}

TEST(BallFilterTest, GatesOutliersAndRestartsAfterAKick) {
  BallFilter dut;
  std::mt19937_64 rng(13);
  const Pose2D robot{};
  const Eigen::Matrix3d pose_cov = Eigen::Matrix3d::Identity() * 1e-4;
  for (int i = 0; i < 20; ++i)
    dut.Update(BallSeenFrom(robot, 2.0, 0.0, &rng), robot, pose_cov, Seconds(0.03 * i));
  // One wild detection is refused...
  EXPECT_FALSE(dut.Update(BallSeenFrom(robot, 4.0, 2.0, &rng), robot, pose_cov, Seconds(0.63)));
  EXPECT_NEAR(dut.state()[0], 2.0, 0.05);
  // ...three in a row restart the track where the ball now is.
  dut.Update(BallSeenFrom(robot, 4.0, 2.0, &rng), robot, pose_cov, Seconds(0.66));
  EXPECT_TRUE(dut.Update(BallSeenFrom(robot, 4.0, 2.0, &rng), robot, pose_cov, Seconds(0.69)));
  EXPECT_NEAR(dut.state()[0], 4.0, 0.3);
  EXPECT_NEAR(dut.state()[1], 2.0, 0.3);
}

TEST(CooperativeBallTest, UsesTeammatesWhenBlindAndIgnoresOutliers) {
  const CooperativeBall dut;
  wisdom::BallEstimate none;
  wisdom::WorldInfo mate;
  mate.robot = 2;
  mate.stamp = Seconds(9.9);
  mate.ball.confidence = 0.9;
  mate.ball.position = {1.0, 2.0};
  mate.ball.velocity = {1.0, 0.0};
  mate.ball.visible = true;
  const auto fused = dut.Fuse(none, 0.05, CooperativeBall::ReportsOf({mate}), Seconds(10.0));
  EXPECT_FALSE(fused.visible);
  EXPECT_GT(fused.confidence, 0.5);
  EXPECT_NEAR(fused.position.x, 1.1, 1e-9);  // moved forward by 0.1 s
  EXPECT_NEAR(fused.position.y, 2.0, 1e-9);

  wisdom::BallEstimate own;
  own.visible = true;
  own.confidence = 1.0;
  own.position = {-3.0, 0.0};
  mate.ball.position = {3.0, 3.0};  // far from what we see: an outlier
  const auto mine = dut.Fuse(own, 0.05, CooperativeBall::ReportsOf({mate}), Seconds(10.0));
  EXPECT_TRUE(mine.visible);
  EXPECT_NEAR(mine.position.x, -3.0, 1e-9);
  // Two consistent reports average, the fresher and surer weighing more.
  mate.ball.position = {-2.8, 0.0};
  mate.ball.velocity = {};
  const auto both = dut.Fuse(own, 0.05, CooperativeBall::ReportsOf({mate}), Seconds(10.0));
  EXPECT_LT(both.position.x, -2.9);
  EXPECT_GT(both.position.x, -3.0);
  // Too old reports are dropped.
  mate.stamp = Seconds(5.0);
  EXPECT_EQ(dut.Fuse(none, 0.05, CooperativeBall::ReportsOf({mate}), Seconds(10.0)).confidence,
            0.0);
}

// Found by tests/fuzz (fuzz_worldstate): a stamp from the bus so far from now
// that now - stamp overflowed 64 bits (undefined behaviour). Such a report is
// from no sensible time: left out, the sensible one still used.
TEST(CooperativeBallTest, AStampTooFarFromNowIsLeftOutWithoutOverflow) {
  const CooperativeBall dut;
  wisdom::WorldInfo far;
  far.robot = 1;
  far.stamp = wisdom::Time(std::numeric_limits<std::int64_t>::min());
  far.ball.confidence = 0.9;
  far.ball.position = {5.0, 5.0};
  wisdom::WorldInfo near = far;
  near.robot = 2;
  near.stamp = wisdom::Time(8875082196097901100);
  near.ball.position = {1.0, 2.0};
  const wisdom::Time now(8875082196097901100);
  const auto fused =
      dut.Fuse(wisdom::BallEstimate{}, 0.05, CooperativeBall::ReportsOf({far, near}), now);
  EXPECT_GT(fused.confidence, 0.5);
  EXPECT_NEAR(fused.position.x, 1.0, 1e-9);
  far.stamp = wisdom::Time(std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(dut.Fuse(wisdom::BallEstimate{}, 0.05, CooperativeBall::ReportsOf({far}),
                     wisdom::Time(std::numeric_limits<std::int64_t>::min()))
                .confidence,
            0.0);
}

}  // namespace
}  // namespace petrel::atlas
