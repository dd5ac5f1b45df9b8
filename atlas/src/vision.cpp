#include "petrel/atlas/vision.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "petrel/wisdom/geometry.h"

namespace petrel::atlas {

struct Vision::Impl {
  cv::Mat self_mask;   // 255 where the ray hits our own body
  cv::Mat not_self;    // its complement
  cv::Mat near_floor;  // 255 where the ray meets the floor within reach of obstacles
  cv::Mat hsv, ball, dark, marker, white, labels, stats, centroids, kernel;
};

RangeCalibration VisionParams::DefaultCalibration() {
  // Fitted by tests/sim/vision_test.cpp (VisionCalibration) on rendered frames.
  RangeCalibration c;
  c.ball = {0.990, 0.012};
  c.obstacle = {1.0, 0.0};
  return c;
}

namespace {

struct Blob {
  int area = 0;
  bool cut = false;        // touches its panel's border: part of it may be missing
  Eigen::Vector2d ground;  // robot frame
};

// Does the bounding box (x0, y0, w, h) touch the border of its region?
bool TouchesBorder(const CameraModel& cam, int x0, int y0, int w, int h) {
  const double cu = x0 + 0.5 * w, cv_ = y0 + 0.5 * h;
  const int region = cam.RegionOf(cu, cv_);
  return cam.RegionOf(x0 - 0.5, cv_) != region || cam.RegionOf(x0 + w + 0.5, cv_) != region ||
         cam.RegionOf(cu, y0 - 0.5) != region || cam.RegionOf(cu, y0 + h + 0.5) != region;
}

wisdom::Detection MakeDetection(wisdom::DetectionKind kind, const Eigen::Vector2d& p,
                                double confidence) {
  wisdom::Detection d;
  d.kind = kind;
  d.range_m = p.norm();
  d.bearing_rad = std::atan2(p.y(), p.x());
  d.confidence = confidence;
  return d;
}

}  // namespace

Vision::Vision(std::shared_ptr<const CameraModel> camera, const VisionParams& params)
    : impl_(std::make_unique<Impl>()), camera_(std::move(camera)), params_(params) {
  if (!camera_) throw std::invalid_argument("Vision: camera model is null");
  const int w = camera_->width(), h = camera_->height();
  impl_->self_mask = cv::Mat::zeros(h, w, CV_8U);
  const Eigen::Vector3d c = camera_->centre();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const auto ray = camera_->PixelRay(u + 0.5, v + 0.5);
      bool self = !ray.has_value();
      if (ray) {
        const double horizontal = std::hypot(ray->x(), ray->y());
        if (horizontal < 1e-6) {
          self = true;
        } else {
          // Height of the ray where it passes the body's radius.
          const double z = c.z() + params_.self_radius * ray->z() / horizontal;
          self = z < params_.self_height;
        }
      }
      if (self) impl_->self_mask.at<std::uint8_t>(v, u) = 255;
    }
  }
  cv::bitwise_not(impl_->self_mask, impl_->not_self);
  // Obstacles stand on the floor: pixels that see the sky (black), the boards or
  // floor far beyond the camera's range cannot be a robot's foot.
  impl_->near_floor = cv::Mat::zeros(h, w, CV_8U);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const auto g = IntersectPlane(*camera_, u + 0.5, v + 0.5, 0.0);
      if (g && g->norm() < params_.max_range + 1.5) impl_->near_floor.at<std::uint8_t>(v, u) = 255;
    }
  }
  cv::bitwise_and(impl_->near_floor, impl_->not_self, impl_->near_floor);
  impl_->kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
}

Vision::~Vision() = default;

wisdom::CameraDetections Vision::Detect(const wisdom::CameraFrame& frame) {
  const int w = camera_->width(), h = camera_->height();
  if (frame.width != w || frame.height != h) {
    throw std::invalid_argument("Vision: frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", expected " + std::to_string(w) +
                                "x" + std::to_string(h));
  }
  const bool rgb = frame.encoding == "rgb8";
  if (!rgb && frame.encoding != "bgr8") {
    throw std::invalid_argument("Vision: encoding '" + frame.encoding + "', expected rgb8 or bgr8");
  }
  if (frame.data.size() != static_cast<std::size_t>(w) * h * 3) {
    throw std::invalid_argument("Vision: frame has " + std::to_string(frame.data.size()) +
                                " bytes, expected " + std::to_string(w * h * 3));
  }
  Impl& m = *impl_;
  const cv::Mat image(h, w, CV_8UC3, const_cast<std::uint8_t*>(frame.data.data()));
  cv::cvtColor(image, m.hsv, rgb ? cv::COLOR_RGB2HSV : cv::COLOR_BGR2HSV);
  const VisionParams& p = params_;

  wisdom::CameraDetections out;
  out.sequence = frame.sequence;
  out.stamp = frame.stamp;

  //---- ball: the largest orange blob, its centroid ray cut at the ball centre's height ----
  cv::inRange(m.hsv, cv::Scalar(p.ball_h_min, p.ball_s_min, p.ball_v_min),
              cv::Scalar(p.ball_h_max, 255, 255), m.ball);
  cv::bitwise_and(m.ball, m.not_self, m.ball);
  const int nb = cv::connectedComponentsWithStats(m.ball, m.labels, m.stats, m.centroids, 8);
  std::vector<Blob> balls;
  for (int i = 1; i < nb; ++i) {
    const int area = m.stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < p.min_ball_pixels) continue;
    Blob b;
    b.area = area;
    // The rays that hit a sphere form a circular cone around the ray to its
    // centre; their mean, each weighted by its pixel's solid angle, is that ray
    // (the blob's centroid is not: wide-angle lenses stretch off-axis blobs).
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const int x0 = m.stats.at<int>(i, cv::CC_STAT_LEFT), y0 = m.stats.at<int>(i, cv::CC_STAT_TOP);
    const int bw = m.stats.at<int>(i, cv::CC_STAT_WIDTH),
              bh = m.stats.at<int>(i, cv::CC_STAT_HEIGHT);
    for (int v = y0; v < y0 + bh; ++v) {
      for (int u = x0; u < x0 + bw; ++u) {
        if (m.labels.at<int>(v, u) != i) continue;
        const auto ray = camera_->PixelRay(u + 0.5, v + 0.5);
        const auto ru = camera_->PixelRay(u + 1.0, v + 0.5), rl = camera_->PixelRay(u, v + 0.5);
        const auto rd = camera_->PixelRay(u + 0.5, v + 1.0), rt = camera_->PixelRay(u + 0.5, v);
        if (!ray) continue;
        const double solid = (ru && rl && rd && rt) ? (*ru - *rl).cross(*rd - *rt).norm() : 0.0;
        sum += solid * *ray;
      }
    }
    if (sum.norm() < 1e-12) continue;
    const Eigen::Vector3d dir = sum.normalized();
    const Eigen::Vector3d c = camera_->centre();
    if (dir.z() >= -1e-6) continue;  // above the horizon: not a ball on the floor
    const double t = (p.ball_radius - c.z()) / dir.z();
    const Eigen::Vector2d g(c.x() + t * dir.x(), c.y() + t * dir.y());
    if (g.norm() > 1.1 * p.max_range) continue;
    b.ground = g;
    b.cut = TouchesBorder(*camera_, x0, y0, bw, bh);
    // Panels overlap: one ball may show in two. Keep the uncut view if there is
    // one, else the area-weighted mean.
    bool merged = false;
    for (Blob& o : balls) {
      if ((o.ground - b.ground).norm() < 2.5 * p.ball_radius) {
        if (o.cut && !b.cut) {
          o = b;
        } else if (o.cut == b.cut) {
          const double wa = o.area, wb = b.area;
          o.ground = (wa * o.ground + wb * b.ground) / (wa + wb);
          o.area += b.area;
        }
        merged = true;
        break;
      }
    }
    if (!merged) balls.push_back(b);
  }
  if (!balls.empty()) {
    const Blob& best = *std::max_element(
        balls.begin(), balls.end(), [](const Blob& a, const Blob& b) { return a.area < b.area; });
    if (best.ground.norm() <= 1.05 * p.max_range) {
      const double conf = std::min(1.0, 0.3 + 0.1 * best.area);
      out.detections.push_back(
          p.calibration.Apply(MakeDetection(wisdom::DetectionKind::kBall, best.ground, conf)));
    }
  }

  //---- obstacles: dark robots (with their team markers); the lowest pixels touch the floor ----
  cv::inRange(m.hsv, cv::Scalar(0, 0, 0), cv::Scalar(180, 255, p.dark_v_max), m.dark);
  cv::inRange(m.hsv, cv::Scalar(p.marker_h_min, p.marker_s_min, p.marker_v_min),
              cv::Scalar(p.marker_h_max, 255, 255), m.marker);
  cv::bitwise_or(m.dark, m.marker, m.dark);
  cv::inRange(m.hsv, cv::Scalar(p.marker2_h_min, p.marker_s_min, p.marker_v_min),
              cv::Scalar(p.marker2_h_max, 255, 255), m.marker);
  cv::bitwise_or(m.dark, m.marker, m.dark);
  cv::bitwise_and(m.dark, m.near_floor, m.dark);
  cv::morphologyEx(m.dark, m.dark, cv::MORPH_OPEN, m.kernel);
  cv::morphologyEx(m.dark, m.dark, cv::MORPH_CLOSE, m.kernel);
  const int no = cv::connectedComponentsWithStats(m.dark, m.labels, m.stats, m.centroids, 8);
  // Per blob, its footprint: the lowest pixel of each column meets the floor.
  // The robot's centre lies one radius beyond the nearest footprint point, on
  // the bearing half-way between the footprint's extreme bearings (a circle
  // seen from outside is symmetric about the line to its centre).
  struct Foot {
    double nearest = 1e9;
    double lo = 0.0, hi = 0.0;  // bearing extent, unwrapped around lo's first value
    bool cut = false;
  };
  std::vector<Foot> feet;
  for (int i = 1; i < no; ++i) {
    if (m.stats.at<int>(i, cv::CC_STAT_AREA) < p.min_obstacle_pixels) continue;
    const int left = m.stats.at<int>(i, cv::CC_STAT_LEFT);
    const int top = m.stats.at<int>(i, cv::CC_STAT_TOP);
    const int width = m.stats.at<int>(i, cv::CC_STAT_WIDTH);
    const int height = m.stats.at<int>(i, cv::CC_STAT_HEIGHT);
    Foot f;
    bool any = false;
    double ref = 0.0;
    for (int u = left; u < left + width; ++u) {
      for (int v = top + height - 1; v >= top; --v) {
        if (m.labels.at<int>(v, u) != i) continue;
        const auto g = IntersectPlane(*camera_, u + 0.5, v + 1.0, 0.01);
        if (g) {
          double bearing = std::atan2(g->y(), g->x());
          if (!any) ref = bearing;
          bearing = ref + wisdom::WrapAngle(bearing - ref);
          f.lo = any ? std::min(f.lo, bearing) : bearing;
          f.hi = any ? std::max(f.hi, bearing) : bearing;
          f.nearest = std::min(f.nearest, g->norm());
          any = true;
        }
        break;
      }
    }
    if (!any || f.nearest > p.max_range) continue;
    f.cut = TouchesBorder(*camera_, left, top, width, height);
    bool merged = false;
    for (Foot& o : feet) {
      // Same robot seen in two overlapping panels: unite the footprints.
      const double mid_o = 0.5 * (o.lo + o.hi), mid_f = 0.5 * (f.lo + f.hi);
      const double gap = std::abs(wisdom::WrapAngle(mid_f - mid_o));
      const double reach = std::atan2(2.0 * p.obstacle_radius, std::min(o.nearest, f.nearest));
      if (gap < reach && std::abs(o.nearest - f.nearest) < 2.0 * p.obstacle_radius) {
        const double shift = mid_o + wisdom::WrapAngle(mid_f - mid_o) - mid_f;
        o.lo = std::min(o.lo, f.lo + shift);
        o.hi = std::max(o.hi, f.hi + shift);
        o.nearest = std::min(o.nearest, f.nearest);
        o.cut = o.cut && f.cut;
        merged = true;
        break;
      }
    }
    if (!merged) feet.push_back(f);
  }
  for (const Foot& f : feet) {
    const double bearing = wisdom::WrapAngle(0.5 * (f.lo + f.hi));
    const double range = f.nearest + p.obstacle_radius;
    wisdom::Detection d;
    d.kind = wisdom::DetectionKind::kObstacle;
    d.range_m = range;
    d.bearing_rad = bearing;
    d.confidence = f.cut ? 0.5 : 0.9;
    out.detections.push_back(p.calibration.Apply(d));
  }

  //---- line points: short white runs in image columns ----
  cv::inRange(m.hsv, cv::Scalar(0, 0, p.white_v_min), cv::Scalar(180, p.white_s_max, 255), m.white);
  cv::bitwise_and(m.white, m.not_self, m.white);
  const int step = std::max(1, w / std::max(1, p.line_columns));
  for (int u = step / 2; u < w; u += step) {
    int v = h - 1;
    while (v >= 0) {
      if (m.white.at<std::uint8_t>(v, u) == 0) {
        --v;
        continue;
      }
      const int run_bottom = v;
      while (v >= 0 && m.white.at<std::uint8_t>(v, u) != 0 &&
             camera_->RegionOf(u + 0.5, v + 0.5) == camera_->RegionOf(u + 0.5, run_bottom + 0.5)) {
        --v;
      }
      const int run_top = v + 1;
      // Runs touching a panel border or the self mask may be cut: skip them.
      const bool cut_below = run_bottom + 1 >= h ||
                             camera_->RegionOf(u + 0.5, run_bottom + 1.5) !=
                                 camera_->RegionOf(u + 0.5, run_bottom + 0.5) ||
                             m.self_mask.at<std::uint8_t>(run_bottom + 1, u) != 0;
      const bool cut_above = run_top == 0 || camera_->RegionOf(u + 0.5, run_top - 0.5) !=
                                                 camera_->RegionOf(u + 0.5, run_top + 0.5);
      if (cut_below || cut_above) continue;
      const auto near = IntersectPlane(*camera_, u + 0.5, run_bottom + 1.0, 0.0);
      const auto far = IntersectPlane(*camera_, u + 0.5, run_top, 0.0);
      if (!near || !far) continue;
      // A painted line seen across is at most a line width deep (plus a pixel);
      // longer runs are posts, nets or lines seen lengthwise.
      const double depth = (*far - *near).norm();
      const auto mid = IntersectPlane(*camera_, u + 0.5, 0.5 * (run_top + run_bottom + 1.0), 0.0);
      if (!mid || mid->norm() > p.max_range) continue;
      const auto one_px = IntersectPlane(*camera_, u + 0.5, run_top - 1.0, 0.0);
      const double px_depth = one_px ? (*one_px - *far).norm() : depth;
      if (depth > 2.0 * p.line_width + 2.0 * px_depth) continue;
      out.detections.push_back(MakeDetection(wisdom::DetectionKind::kLinePoint, *mid, 0.5));
      if (out.detections.size() >= wisdom::kMaxDetections) return out;
    }
  }
  return out;
}

}  // namespace petrel::atlas
