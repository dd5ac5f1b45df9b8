// Tests for atlas/src/video_capture_camera.cpp with a video file written here.
#include "petrel/atlas/video_capture_camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace petrel::atlas {
namespace {

TEST(VideoCaptureCameraTest, ReadsAVideoFileFrameByFrame) {
  const std::string path =
      ::testing::TempDir() + "petrel_video_" + std::to_string(getpid()) + ".avi";
  {
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(64, 48));
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 5; ++i) {
      cv::Mat f(48, 64, CV_8UC3, cv::Scalar(0, 120, 0));
      cv::circle(f, cv::Point(10 + 10 * i, 24), 5, cv::Scalar(0, 100, 255), cv::FILLED);
      w.write(f);
    }
  }
  wisdom::ManualClock clock(wisdom::Seconds(1.0));
  VideoCaptureCamera dut(path, clock);
  int frames = 0;
  while (auto f = dut.Grab()) {
    ++frames;
    EXPECT_EQ(f->width, 64);
    EXPECT_EQ(f->height, 48);
    EXPECT_EQ(f->encoding, "bgr8");
    EXPECT_EQ(f->data.size(), 64u * 48 * 3);
    EXPECT_EQ(f->sequence, static_cast<std::uint64_t>(frames));
    EXPECT_EQ(f->stamp, wisdom::Seconds(1.0));
    // The orange dot moved right by 10 px per frame (JPEG: roughly).
    const std::uint8_t* px = &f->data[(24 * 64 + (10 + 10 * (frames - 1))) * 3];
    EXPECT_GT(px[2], 180);  // red channel of BGR
  }
  EXPECT_EQ(frames, 5);
  std::remove(path.c_str());
}

// A video file standing in for a camera: frames come at its rate of the
// clock, and a looping file never ends.
TEST(VideoCaptureCameraTest, PacesAndLoopsAFile) {
  const std::string path =
      ::testing::TempDir() + "petrel_video_paced_" + std::to_string(getpid()) + ".avi";
  {
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(32, 24));
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 3; ++i) w.write(cv::Mat(24, 32, CV_8UC3, cv::Scalar(0, 50 * i, 0)));
  }
  wisdom::ManualClock clock(wisdom::Seconds(2.0));
  VideoCaptureOptions options;
  options.file_fps = 0.0;  // the file's own 10 fps
  options.loop = true;
  VideoCaptureCamera dut(path, clock, options);
  int frames = 0;
  for (int tick = 0; tick < 100; ++tick) {  // 2 s of 50 Hz control ticks
    if (dut.Grab()) ++frames;
    clock.Advance(wisdom::Seconds(0.02));
  }
  EXPECT_EQ(frames, 20);  // 10 per second, the 3 frames over and over
  std::remove(path.c_str());
}

TEST(VideoCaptureCameraTest, MissingSourcesAreNamed) {
  wisdom::ManualClock clock;
  EXPECT_THAT([&] { VideoCaptureCamera("/nonexistent/petrel.avi", clock); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  ::testing::HasSubstr("video file /nonexistent/petrel.avi")));
  EXPECT_THAT([&] { VideoCaptureCamera("/dev/video97", clock); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  ::testing::HasSubstr("V4L2 device /dev/video97")));
}

}  // namespace
}  // namespace petrel::atlas
