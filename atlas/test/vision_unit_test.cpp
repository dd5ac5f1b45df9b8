// Tests for atlas/src/vision.cpp on images drawn through the camera model
// (the rendered-frame test with the simulator is tests/sim/vision_test.cpp).
#include "petrel/atlas/vision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace petrel::atlas {
namespace {

class Canvas {
 public:
  explicit Canvas(const PanoramicCameraModel& cam) : cam_(cam) {
    image_ = cv::Mat(cam.height(), cam.width(), CV_8UC3, cv::Scalar(40, 130, 35));  // green, RGB
  }
  // Fills the pixels whose ray hits the floor inside @p inside(x, y).
  template <typename F>
  void Floor(F inside, const cv::Scalar& rgb) {
    for (int v = 0; v < image_.rows; ++v) {
      for (int u = 0; u < image_.cols; ++u) {
        const auto g = IntersectPlane(cam_, u + 0.5, v + 0.5, 0.0);
        if (g && inside(g->x(), g->y()))
          image_.at<cv::Vec3b>(v, u) = cv::Vec3b(rgb[0], rgb[1], rgb[2]);
      }
    }
  }
  // Fills the pixels whose ray passes within @p radius of the point @p c.
  void Sphere(const Eigen::Vector3d& c, double radius, const cv::Scalar& rgb) {
    for (int v = 0; v < image_.rows; ++v) {
      for (int u = 0; u < image_.cols; ++u) {
        const auto ray = cam_.PixelRay(u + 0.5, v + 0.5);
        if (!ray) continue;
        const Eigen::Vector3d oc = c - cam_.centre();
        const double t = oc.dot(*ray);
        if (t > 0 && (oc - t * *ray).norm() < radius) {
          image_.at<cv::Vec3b>(v, u) = cv::Vec3b(rgb[0], rgb[1], rgb[2]);
        }
      }
    }
  }
  // Fills the pixels whose ray hits a vertical cylinder (x, y, radius, height).
  void Cylinder(double x, double y, double r, double h, const cv::Scalar& rgb) {
    for (int v = 0; v < image_.rows; ++v) {
      for (int u = 0; u < image_.cols; ++u) {
        const auto ray = cam_.PixelRay(u + 0.5, v + 0.5);
        if (!ray) continue;
        for (double t = 0.0; t < 8.0; t += 0.01) {
          const Eigen::Vector3d p = cam_.centre() + t * *ray;
          if (p.z() < 0) break;
          if (p.z() <= h && std::hypot(p.x() - x, p.y() - y) <= r) {
            image_.at<cv::Vec3b>(v, u) = cv::Vec3b(rgb[0], rgb[1], rgb[2]);
            break;
          }
        }
      }
    }
  }
  wisdom::CameraFrame Frame() const {
    wisdom::CameraFrame f;
    f.width = image_.cols;
    f.height = image_.rows;
    f.encoding = "rgb8";
    f.data.assign(image_.data, image_.data + image_.total() * 3);
    return f;
  }

 private:
  const PanoramicCameraModel& cam_;
  cv::Mat image_;
};

std::vector<wisdom::Detection> Of(const wisdom::CameraDetections& d, wisdom::DetectionKind k) {
  std::vector<wisdom::Detection> out;
  for (const auto& x : d.detections) {
    if (x.kind == k) out.push_back(x);
  }
  return out;
}

TEST(VisionTest, FindsTheBallWhereTheCameraModelPutsIt) {
  auto cam = std::make_shared<PanoramicCameraModel>();
  VisionParams params;
  params.calibration = {};  // the raw geometry
  Vision dut(cam, params);
  for (const double yaw : {0.0, 0.9, 2.0, -2.6}) {
    for (const double r : {0.8, 2.0, 3.5}) {
      Canvas canvas(*cam);
      canvas.Sphere({r * std::cos(yaw), r * std::sin(yaw), 0.11}, 0.11, cv::Scalar(255, 110, 0));
      const auto balls = Of(dut.Detect(canvas.Frame()), wisdom::DetectionKind::kBall);
      ASSERT_EQ(balls.size(), 1u) << "yaw " << yaw << " r " << r;
      SCOPED_TRACE(::testing::Message() << "yaw " << yaw << " r " << r);
      EXPECT_NEAR(balls[0].bearing_rad, yaw, 0.03);
      EXPECT_NEAR(balls[0].range_m, r, 0.05 + 0.04 * r);
    }
  }
}

TEST(VisionTest, FindsRobotsAndLinesButNotItself) {
  auto cam = std::make_shared<PanoramicCameraModel>();
  Vision dut(cam);
  Canvas canvas(*cam);
  // Our own body (masked), a white line 2 m to the left, a black robot 2.5 m behind-right.
  canvas.Cylinder(0.0, 0.0, 0.24, 0.31, cv::Scalar(10, 10, 10));
  canvas.Floor([](double, double y) { return std::abs(y - 2.0) < 0.0625; },
               cv::Scalar(255, 255, 255));
  const double bx = 2.5 * std::cos(-2.3), by = 2.5 * std::sin(-2.3);
  canvas.Cylinder(bx, by, 0.24, 0.31, cv::Scalar(10, 10, 10));
  const wisdom::CameraDetections d = dut.Detect(canvas.Frame());
  const auto obstacles = Of(d, wisdom::DetectionKind::kObstacle);
  ASSERT_EQ(obstacles.size(), 1u);
  EXPECT_NEAR(obstacles[0].bearing_rad, -2.3, 0.05);
  EXPECT_NEAR(obstacles[0].range_m, 2.5, 0.15);
  const auto lines = Of(d, wisdom::DetectionKind::kLinePoint);
  ASSERT_GT(lines.size(), 20u);
  for (const auto& p : lines) {
    EXPECT_NEAR(p.range_m * std::sin(p.bearing_rad), 2.0, 0.08);
  }
  EXPECT_TRUE(Of(d, wisdom::DetectionKind::kBall).empty());
}

TEST(VisionTest, RefusesFramesOfTheWrongShape) {
  Vision dut(std::make_shared<PanoramicCameraModel>());
  wisdom::CameraFrame f;
  f.width = 640;
  f.height = 480;
  EXPECT_THROW(dut.Detect(f), std::invalid_argument);
  f.width = 320;
  f.height = 240;
  f.encoding = "mono8";
  f.data.resize(320 * 240);
  EXPECT_THROW(dut.Detect(f), std::invalid_argument);
  EXPECT_THROW(Vision(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace petrel::atlas
