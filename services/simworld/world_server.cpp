#include "world_server.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace petrel::simworld {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

wisdom::DetectionKind KindOf(sim::Sighting::Kind k) {
  switch (k) {
    case sim::Sighting::Kind::kBall: return wisdom::DetectionKind::kBall;
    case sim::Sighting::Kind::kObstacle: return wisdom::DetectionKind::kObstacle;
    case sim::Sighting::Kind::kGoalPost: return wisdom::DetectionKind::kGoalPost;
    case sim::Sighting::Kind::kLinePoint: return wisdom::DetectionKind::kLinePoint;
  }
  return wisdom::DetectionKind::kBall;
}

}  // namespace

CameraMode ParseCameraMode(const std::string& name) {
  if (name == "none") return CameraMode::kNone;
  if (name == "synthetic") return CameraMode::kSynthetic;
  if (name == "rendered") return CameraMode::kRendered;
  throw std::invalid_argument("camera mode '" + name + "': expected none, synthetic or rendered");
}

// One robot's device endpoints (in its private partition) and camera.
struct WorldServer::Robot {
  std::unique_ptr<comms::Reader<wisdom::WheelVelocityCommand>> wheels;
  std::unique_ptr<comms::Reader<wisdom::KickerCommand>> kicker;
  std::unique_ptr<comms::Reader<wisdom::BallHandlerCommand>> handler;
  std::unique_ptr<comms::Writer<wisdom::OdometryReading>> odometry;
  std::unique_ptr<comms::Writer<wisdom::CameraFrame>> frames;
  std::unique_ptr<comms::Writer<wisdom::CameraDetections>> detections;
  std::unique_ptr<sim::SyntheticCamera> camera;
  std::unique_ptr<comms::Reader<comms::SimTickDone>> done;  // lockstep only
  wisdom::Time done_at{-1};                                 // the newest time it is done with
  Clock::time_point done_wall;                              // when that came (real time)
  bool skipped = false;                                     // the gate gave up on it (said once)
  bool matched = false;  // its answers' writer matched once (answers can come before the match)
  double last_command = 0.0;
  std::uint64_t sequence = 0;
  std::vector<wisdom::KickerCommand> kicks;
};

WorldServer::WorldServer(const WorldServerConfig& config) : config_(config) {
  config_.spec.render_support = config.camera == CameraMode::kRendered;
  model_ = sim::Model::Create(config_.spec);
  state_ = std::make_unique<sim::State>(*model_);
  if (config.camera == CameraMode::kRendered) renderer_ = std::make_unique<sim::Renderer>(*model_);
  comms::ParticipantConfig pc = config.participant;
  if (pc.name.empty()) pc.name = "petrel/simworld";
  participant_ = comms::Participant::Create(pc);
  clock_writer_ = participant_->CreateWriter<comms::SimClockTick>();
  truth_writer_ = participant_->CreateWriter<comms::GroundTruth>();
  placement_reader_ = participant_->CreateReader<comms::BallPlacement>();
  for (int i = 0; i < model_->num_robots(); ++i) {
    const sim::RobotHandle& h = model_->robot(i);
    const comms::EndpointOptions at{h.team, h.number};
    auto r = std::make_unique<Robot>();
    r->wheels = participant_->CreateReader<wisdom::WheelVelocityCommand>(at);
    r->kicker = participant_->CreateReader<wisdom::KickerCommand>(at);
    r->handler = participant_->CreateReader<wisdom::BallHandlerCommand>(at);
    r->odometry = participant_->CreateWriter<wisdom::OdometryReading>(at);
    const auto& gated = config.lockstep_teams;
    if (config.lockstep &&
        (gated.empty() || std::find(gated.begin(), gated.end(), h.team) != gated.end())) {
      r->done = participant_->CreateReader<comms::SimTickDone>(at);
      r->done->SetWakeup(&gate_wakeup_);
    }
    if (config.camera == CameraMode::kRendered) {
      r->frames = participant_->CreateWriter<wisdom::CameraFrame>(at);
    } else if (config.camera == CameraMode::kSynthetic) {
      r->detections = participant_->CreateWriter<wisdom::CameraDetections>(at);
      r->camera = std::make_unique<sim::SyntheticCamera>(
          config.synthetic, config.spec.seed * 1000003u + static_cast<std::uint64_t>(i));
    }
    robots_.push_back(std::move(r));
  }
  started_ = Clock::now();
}

WorldServer::~WorldServer() {
  for (const auto& r : robots_) {
    if (r->done) r->done->SetWakeup(nullptr);
  }
}

bool WorldServer::WaitForRobots(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  auto left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  };
  for (const auto& r : robots_) {
    if (!r->wheels->WaitForWriters(1, left()) || !r->kicker->WaitForWriters(1, left()) ||
        !r->handler->WaitForWriters(1, left()) || !r->odometry->WaitForReaders(1, left())) {
      return false;
    }
    if (r->frames && !r->frames->WaitForReaders(1, left())) return false;
    if (r->detections && !r->detections->WaitForReaders(1, left())) return false;
  }
  return true;
}

void WorldServer::TakeCommands() {
  const double now = state_->time();
  placements_.clear();
  placement_reader_->Take(&placements_);
  for (const comms::BallPlacement& p : placements_) {
    const wisdom::FieldGeometry& f = config_.spec.field;
    if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) ||
        std::abs(p.position.x) > f.half_length() + f.run_off ||
        std::abs(p.position.y) > f.half_width() + f.run_off) {
      if (stats_.placements_refused++ == 0) {
        spdlog::warn(
            "refusing a BallPlacement at ({:g}, {:g}): off the floor (expected |x| <= {:g}, "
            "|y| <= {:g}); later ones are only counted",
            p.position.x, p.position.y, f.half_length() + f.run_off, f.half_width() + f.run_off);
      }
      continue;
    }
    sim::PlaceBall(*model_, p.position, {0.0, 0.0}, state_.get());
    ++stats_.ball_placements;
  }
  kick_orders_.clear();
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = *robots_[i];
    const int index = static_cast<int>(i);
    if (auto w = r.wheels->TakeLatest()) {
      sim::SetWheelVelocities(*model_, index, w->wheel_rad_s, state_.get());
      r.last_command = now;
    } else if (now - r.last_command > config_.command_timeout) {
      // The motor boards' watchdog: no set point for a while, stop.
      sim::SetWheelVelocities(*model_, index, {0.0, 0.0, 0.0}, state_.get());
    }
    if (auto h = r.handler->TakeLatest()) {
      sim::SetBallHandler(*model_, index, h->engaged, h->drum_rad_s, state_.get());
    }
    r.kicks.clear();
    r.kicker->Take(&r.kicks);
    for (const wisdom::KickerCommand& k : r.kicks) {
      kick_orders_.push_back({index, k.strength, k.lob_angle_rad});
    }
  }
  // The step's kicks act together: in a duel neither team's kick overwrites
  // the other's by coming later in the robots' order.
  if (!kick_orders_.empty()) sim::KickTogether(*model_, kick_orders_, state_.get());
}

void WorldServer::Publish() {
  const double t = state_->time();
  const wisdom::Time stamp = wisdom::Seconds(t);
  const double eps = 1e-9;
  // The cameras' frames go out before the clock's tick: a robot reads its
  // camera when the tick wakes it, so every robot has its frame by then (after
  // the tick, the robots of the team written last missed it more often).
  if (config_.camera != CameraMode::kNone && t + eps >= next_camera_) {
    next_camera_ += config_.camera_period;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = *robots_[i];
      const int index = static_cast<int>(i);
      const auto t0 = Clock::now();
      if (config_.camera == CameraMode::kSynthetic) {
        wisdom::CameraDetections d;
        d.sequence = ++r.sequence;
        d.stamp = stamp;
        for (const sim::Sighting& s : r.camera->Observe(*model_, *state_, index)) {
          if (d.detections.size() >= wisdom::kMaxDetections) break;
          d.detections.push_back({KindOf(s.kind), s.range_m, s.bearing_rad, s.confidence});
        }
        stats_.frame_s += Since(t0);
        r.detections->Write(d);
      } else {
        renderer_->RenderRobotCamera(*model_, index, state_.get(), &image_);
        wisdom::CameraFrame f;
        f.sequence = ++r.sequence;
        f.stamp = stamp;
        f.width = image_.width;
        f.height = image_.height;
        f.encoding = "rgb8";
        f.data = image_.rgb;
        stats_.frame_s += Since(t0);
        if (frame_hook_) frame_hook_(index, f);
        r.frames->Write(f);
      }
      ++stats_.frames;
    }
  }
  if (t + eps >= next_sensor_) {
    next_sensor_ += config_.sensor_period;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = *robots_[i];
      const int index = static_cast<int>(i);
      // The motor board's ODOMETRY frame: encoders and gyro latched together.
      wisdom::OdometryReading o;
      o.sequence = ++r.sequence;
      o.stamp = stamp;
      o.ticks = sim::ReadEncoders(*model_, *state_, index);
      o.gyro_rad_s = sim::ReadGyro(*model_, index, state_.get());
      o.battery_percent = sim::ReadBattery(*model_, *state_, index);
      r.odometry->Write(o);
    }
    comms::SimClockTick tick;
    tick.step = state_->step_count();
    tick.sim_time = stamp;
    const double wall = Since(started_);
    tick.real_time_factor = wall > 0 ? t / wall : 0.0;
    clock_writer_->Write(tick);
    last_tick_ = tick;
    last_tick_wall_ = Clock::now();
    if (config_.lockstep) ungated_.push_back(stamp);
  }
  if (t + eps >= next_truth_) {
    next_truth_ += config_.truth_period;
    comms::GroundTruth g;
    g.step = state_->step_count();
    g.sim_time = stamp;
    for (int i = 0; i < model_->num_robots() && g.robots.size() < comms::kMaxTruthBodies; ++i) {
      const sim::RobotTruth rt = sim::GetRobotTruth(*model_, *state_, i);
      comms::BodyTruth b;
      b.team = model_->robot(i).team;
      b.robot = model_->robot(i).number;
      b.pose = rt.pose;
      b.velocity = rt.velocity;
      b.angular_velocity = rt.angular_velocity;
      g.robots.push_back(b);
    }
    const sim::BallTruth bt = sim::GetBallTruth(*model_, *state_);
    g.ball.position = bt.position;
    g.ball.velocity = bt.velocity;
    if (bt.held_by >= 0) {
      g.ball.held_by_team = model_->robot(bt.held_by).team;
      g.ball.held_by_robot = model_->robot(bt.held_by).number;
    }
    truth_writer_->Write(g);
  }
}

void WorldServer::Step() {
  const auto t0 = Clock::now();
  TakeCommands();
  const auto t1 = Clock::now();
  sim::Step(*model_, state_.get());
  const auto t2 = Clock::now();
  const double frame_before = stats_.frame_s;
  Publish();
  stats_.physics_s += std::chrono::duration<double>(t2 - t1).count();
  stats_.io_s +=
      std::chrono::duration<double>(t1 - t0).count() + Since(t2) - (stats_.frame_s - frame_before);
  ++stats_.steps;
}

bool WorldServer::RobotsDone(wisdom::Time tick) {
  const auto now = Clock::now();
  bool done = true;
  std::size_t gone = 0;
  std::size_t gated = 0;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = *robots_[i];
    if (!r.done) continue;  // a team the gate does not wait for
    ++gated;
    while (auto d = r.done->TakeLatest()) {
      if (d->sim_time > r.done_at) {
        r.done_at = d->sim_time;
        r.done_wall = now;
      }
    }
    if (r.done_at >= tick) {
      r.skipped = false;
      continue;
    }
    // Whom not to wait for: a robot whose process is gone, one never heard
    // after lockstep_wait_s, one silent for lockstep_stall_s (real time: the
    // world must not stop for a robot that is not there).
    const bool heard = r.done_at.count() >= 0;
    const bool matched = r.done->matched_writers() > 0;
    const char* why = nullptr;
    if (r.matched && !matched) {
      why = "its process is gone";
      ++gone;
    } else if (!heard && now - started_ > std::chrono::duration<double>(config_.lockstep_wait_s)) {
      why = "it never said it is done with a tick";
    } else if (heard &&
               now - r.done_wall > std::chrono::duration<double>(config_.lockstep_stall_s)) {
      why = "it stopped answering";
    }
    r.matched |= matched;
    if (why == nullptr) {
      done = false;
    } else if (!r.skipped) {
      r.skipped = true;
      ++stats_.gate_skipped;
      const sim::RobotHandle& h = model_->robot(static_cast<int>(i));
      spdlog::warn("lockstep goes on without robot {}/{} at t = {:.3f} s: {}", h.team, h.number,
                   wisdom::ToSeconds(tick), why);
    }
  }
  if (gone == gated && stats_.robots_gone_t_s < 0) {
    stats_.robots_gone_t_s = state_->time();
    stats_.robots_gone_wall_s = Since(started_);
  }
  return done;
}

void WorldServer::Gate() {
  const double t = state_->time();
  bool waited = false;
  const auto t0 = Clock::now();
  while (!ungated_.empty() &&
         wisdom::ToSeconds(ungated_.front()) + config_.lockstep_slack <= t + 1e-9) {
    if (RobotsDone(ungated_.front())) {
      ungated_.pop_front();
      continue;
    }
    waited = true;
    // Woken by any robot's answer; every 100 ms the last tick again, for a
    // robot that joins late (the clock is volatile) or lost its answer, and
    // so that the robots know the world is still there.
    const auto repeat = last_tick_wall_ + std::chrono::milliseconds(100);
    if (Clock::now() >= repeat) {
      clock_writer_->Write(last_tick_);
      last_tick_wall_ = Clock::now();
      continue;
    }
    gate_wakeup_.WaitUntil(repeat);
  }
  if (waited) {
    ++stats_.gate_waits;
    stats_.gate_wait_s += Since(t0);
  }
}

void WorldServer::Run(double seconds, double real_time_factor) {
  const double end = state_->time() + seconds;
  const auto wall0 = Clock::now();
  const double sim0 = state_->time();
  while (state_->time() + 1e-9 < end) {
    if (config_.lockstep) Gate();
    Step();
    if (real_time_factor > 0.0) {
      const auto due =
          wall0 + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>((state_->time() - sim0) / real_time_factor));
      std::this_thread::sleep_until(due);  // pacing of the service loop, not of logic
    }
  }
}

}  // namespace petrel::simworld
