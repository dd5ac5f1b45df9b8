// The team bus side: plain C++ types through petrel::comms.
#include <condition_variable>
#include <mutex>

#include "latency.h"
#include "petrel/comms/participant.h"
#include "petrel/wisdom/world_info.h"

namespace petrel::bench {
namespace {

comms::ParticipantConfig Config(Wire wire, int domain, int robot, const std::string& security) {
  comms::ParticipantConfig c;
  if (!security.empty()) c.security = {security, "replay"};
  c.domain_id = domain;
  c.team = "ping";
  c.robot = robot;
  c.transport = wire == Wire::kSharedMemory ? comms::Transport::kSharedMemory
                                            : comms::Transport::kUdpLoopback;
  return c;
}

// A WorldInfo as a robot sends it in a match: five obstacles, role and behaviour.
wisdom::WorldInfo TypicalWorldInfo() {
  wisdom::WorldInfo w;
  w.team = "ping";
  w.robot = 1;
  w.pose = {1.0, 2.0, 0.5};
  w.pose_covariance = {0.01, 0, 0, 0, 0.01, 0, 0, 0, 0.002};
  w.velocity = {0.5, 0.1};
  w.motors_on = w.running = w.kicker_operational = true;
  w.ball = {true, {3.0, 1.0}, {0.2, 0.0}, 0.9, std::chrono::milliseconds(30)};
  for (int i = 0; i < 5; ++i) w.obstacles.push_back({{1.0 * i, -1.0}, {0, 0}, 0.25, 0.8});
  w.role = "RoleAttacker";
  w.behavior = "BehaviorBaseAttack";
  return w;
}

wisdom::CommitmentMessage TypicalCommitment() {
  wisdom::CommitmentMessage m;
  m.team = "ping";
  m.sender = 1;
  m.addressee = 2;
  m.kind = wisdom::CommitmentKind::kRequest;
  m.behavior = wisdom::RelationalBehavior::kShortPass;
  m.attempt = 7;
  m.requester = 1;
  return m;
}

template <typename T>
class BusPinger final : public Pinger {
 public:
  BusPinger(Wire wire, int domain, const std::string& security, T sample)
      : participant_(comms::Participant::Create(Config(wire, domain, 1, security))),
        writer_(participant_->CreateWriter<T>({"ping", 1})),
        reader_(participant_->CreateReader<T>({"pong", 1})),
        sample_(std::move(sample)) {
    reader_->SetListener([this](const T& s) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        answered_ = s.sequence;
      }
      cv_.notify_one();
    });
  }
  ~BusPinger() override { reader_->SetListener(nullptr); }

  bool WaitMatched(std::chrono::milliseconds timeout) override {
    return writer_->WaitForReaders(1, timeout) && reader_->WaitForWriters(1, timeout);
  }

  double RoundTrip(std::chrono::milliseconds timeout) override {
    sample_.sequence = ++sequence_;
    const auto start = std::chrono::steady_clock::now();
    writer_->Write(sample_);
    std::unique_lock<std::mutex> lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [&] { return answered_ == sequence_; })) return -1.0;
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
        .count();
  }

 private:
  std::unique_ptr<comms::Participant> participant_;
  std::unique_ptr<comms::Writer<T>> writer_;
  std::unique_ptr<comms::Reader<T>> reader_;
  T sample_;
  std::uint64_t sequence_ = 0;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t answered_ = 0;
};

template <typename T>
void Echo(Wire wire, int domain, const std::string& security,
          const std::function<void()>& wait_until_stopped) {
  auto participant = comms::Participant::Create(Config(wire, domain, 2, security));
  auto writer = participant->CreateWriter<T>({"pong", 1});
  auto reader = participant->CreateReader<T>({"ping", 1});
  reader->SetListener([&](const T& s) { writer->Write(s); });
  wait_until_stopped();
  reader->SetListener(nullptr);
}

}  // namespace

std::unique_ptr<Pinger> MakeBusPinger(Payload payload, Wire wire, int domain,
                                      const std::string& security) {
  if (payload == Payload::kWorldInfo) {
    return std::make_unique<BusPinger<wisdom::WorldInfo>>(wire, domain, security,
                                                          TypicalWorldInfo());
  }
  return std::make_unique<BusPinger<wisdom::CommitmentMessage>>(wire, domain, security,
                                                                TypicalCommitment());
}

void RunBusEcho(Payload payload, Wire wire, int domain, const std::string& security,
                const std::function<void()>& wait_until_stopped) {
  if (payload == Payload::kWorldInfo) {
    Echo<wisdom::WorldInfo>(wire, domain, security, wait_until_stopped);
  } else {
    Echo<wisdom::CommitmentMessage>(wire, domain, security, wait_until_stopped);
  }
}

}  // namespace petrel::bench
