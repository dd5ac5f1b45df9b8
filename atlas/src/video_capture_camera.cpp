#include "petrel/atlas/video_capture_camera.h"

#include <cctype>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace petrel::atlas {

struct VideoCaptureCamera::Impl {
  cv::VideoCapture capture;
  cv::Mat frame;
};

namespace {

// "3" or "/dev/video3" -> 3; anything else -> -1.
int DeviceIndex(const std::string& source) {
  std::string digits = source;
  const std::string prefix = "/dev/video";
  if (source.rfind(prefix, 0) == 0) digits = source.substr(prefix.size());
  if (digits.empty()) return -1;
  for (const char c : digits) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  }
  return std::stoi(digits);
}

}  // namespace

VideoCaptureCamera::VideoCaptureCamera(const std::string& source, const wisdom::Clock& clock,
                                       int width, int height)
    : impl_(std::make_unique<Impl>()), source_(source), clock_(clock) {
  const int index = DeviceIndex(source);
  is_device_ = index >= 0;
  const bool opened = is_device_ ? impl_->capture.open(index, cv::CAP_V4L2)
                                 : impl_->capture.open(source, cv::CAP_ANY);
  if (!opened || !impl_->capture.isOpened()) {
    throw std::runtime_error("VideoCaptureCamera: cannot open " +
                             std::string(is_device_ ? "V4L2 device " : "video file ") + source);
  }
  if (is_device_ && width > 0 && height > 0) {
    impl_->capture.set(cv::CAP_PROP_FRAME_WIDTH, width);
    impl_->capture.set(cv::CAP_PROP_FRAME_HEIGHT, height);
  }
}

VideoCaptureCamera::~VideoCaptureCamera() = default;

std::optional<wisdom::CameraFrame> VideoCaptureCamera::Grab() {
  if (!impl_->capture.read(impl_->frame) || impl_->frame.empty()) {
    if (is_device_) throw std::runtime_error("VideoCaptureCamera: " + source_ + " stopped");
    return std::nullopt;  // end of the file
  }
  cv::Mat bgr;
  if (impl_->frame.type() == CV_8UC3) {
    bgr = impl_->frame;
  } else {
    impl_->frame.convertTo(bgr, CV_8U);
    if (bgr.channels() == 1) {
      cv::Mat three;
      cv::merge(std::vector<cv::Mat>{bgr, bgr, bgr}, three);
      bgr = three;
    }
  }
  if (!bgr.isContinuous()) bgr = bgr.clone();
  wisdom::CameraFrame out;
  out.sequence = ++sequence_;
  out.stamp = clock_.Now();
  out.width = bgr.cols;
  out.height = bgr.rows;
  out.encoding = "bgr8";
  out.data.assign(bgr.data, bgr.data + bgr.total() * bgr.elemSize());
  return out;
}

}  // namespace petrel::atlas
