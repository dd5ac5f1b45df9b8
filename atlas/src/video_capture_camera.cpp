#include "petrel/atlas/video_capture_camera.h"

#include <atomic>
#include <cctype>
#include <condition_variable>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <thread>

namespace petrel::atlas {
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

// @p raw as a continuous 3-channel 8-bit image.
cv::Mat ToBgr(const cv::Mat& raw) {
  cv::Mat bgr;
  if (raw.type() == CV_8UC3) {
    bgr = raw;
  } else {
    raw.convertTo(bgr, CV_8U);
    if (bgr.channels() == 1) {
      cv::Mat three;
      cv::merge(std::vector<cv::Mat>{bgr, bgr, bgr}, three);
      bgr = three;
    }
  }
  if (!bgr.isContinuous()) bgr = bgr.clone();
  return bgr;
}

}  // namespace

struct VideoCaptureCamera::Impl {
  cv::VideoCapture capture;
  cv::Mat frame;
  // A file: when the next frame is due (paced files), and its period.
  double file_period_s = 0.0;
  std::optional<wisdom::Time> next_due;
  // A device read by its own thread: the newest frame, not yet returned.
  std::thread reader;
  std::atomic<bool> stop{false};
  std::mutex mutex;
  cv::Mat newest;
  bool fresh = false;
  std::string failure;

  ~Impl() {
    stop = true;
    if (reader.joinable()) reader.join();
  }
};

VideoCaptureCamera::VideoCaptureCamera(const std::string& source, const wisdom::Clock& clock,
                                       const VideoCaptureOptions& options)
    : impl_(std::make_unique<Impl>()), source_(source), clock_(clock), options_(options) {
  const int index = DeviceIndex(source);
  is_device_ = index >= 0;
  const bool opened = is_device_ ? impl_->capture.open(index, cv::CAP_V4L2)
                                 : impl_->capture.open(source, cv::CAP_ANY);
  if (!opened || !impl_->capture.isOpened()) {
    throw std::runtime_error("VideoCaptureCamera: cannot open " +
                             std::string(is_device_ ? "V4L2 device " : "video file ") + source);
  }
  if (is_device_ && options.width > 0 && options.height > 0) {
    impl_->capture.set(cv::CAP_PROP_FRAME_WIDTH, options.width);
    impl_->capture.set(cv::CAP_PROP_FRAME_HEIGHT, options.height);
  }
  if (!is_device_ && options.file_fps >= 0.0) {
    double fps = options.file_fps > 0.0 ? options.file_fps : impl_->capture.get(cv::CAP_PROP_FPS);
    impl_->file_period_s = fps > 0.0 ? 1.0 / fps : 0.0;
  }
  if (is_device_ && options.device_thread) {
    Impl* impl = impl_.get();
    impl_->reader = std::thread([impl, source] {
      cv::Mat f;
      while (!impl->stop) {
        // read() blocks until the device delivers (its frame rate paces the thread).
        if (!impl->capture.read(f) || f.empty()) {
          std::lock_guard<std::mutex> lock(impl->mutex);
          impl->failure = "VideoCaptureCamera: " + source + " stopped";
          return;
        }
        std::lock_guard<std::mutex> lock(impl->mutex);
        f.copyTo(impl->newest);
        impl->fresh = true;
      }
    });
  }
}

VideoCaptureCamera::~VideoCaptureCamera() = default;

std::optional<wisdom::CameraFrame> VideoCaptureCamera::Grab() {
  cv::Mat bgr;
  if (is_device_ && options_.device_thread) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (!impl_->failure.empty()) throw std::runtime_error(impl_->failure);
    if (!impl_->fresh) return std::nullopt;
    impl_->fresh = false;
    bgr = ToBgr(impl_->newest).clone();
  } else {
    const wisdom::Time now = clock_.Now();
    if (!is_device_ && impl_->file_period_s > 0.0) {
      if (impl_->next_due && now < *impl_->next_due) return std::nullopt;
      impl_->next_due =
          (impl_->next_due ? *impl_->next_due : now) + wisdom::Seconds(impl_->file_period_s);
      if (*impl_->next_due < now) impl_->next_due = now;  // fell behind: do not burst
    }
    bool got = impl_->capture.read(impl_->frame) && !impl_->frame.empty();
    if (!got && !is_device_ && options_.loop) {
      impl_->capture.set(cv::CAP_PROP_POS_FRAMES, 0);
      got = impl_->capture.read(impl_->frame) && !impl_->frame.empty();
    }
    if (!got) {
      if (is_device_) throw std::runtime_error("VideoCaptureCamera: " + source_ + " stopped");
      return std::nullopt;  // the end of the file
    }
    bgr = ToBgr(impl_->frame);
  }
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
