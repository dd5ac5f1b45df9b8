#include "qos.h"

#include "petrel/wisdom/commitment.h"

namespace petrel::comms::internal {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

// Fast DDS 2.9 sends a heartbeat every 3 s by default: a lost reliable sample
// would wait that long for repair. 100 ms keeps repair well inside the
// referee's and the devices' needs; the commitment topic repairs faster.
const Duration_t kHeartbeatPeriod(0, 100'000'000);

struct TopicQos {
  bool reliable = false;
  bool keep_all =
      false;  // never replace an unacknowledged sample (writer) or an untaken one (reader)
  bool transient_local = false;
  int writer_depth = 1;
  int reader_depth = 1;
  Duration_t deadline = eprosima::fastrtps::c_TimeInfinite;
  Duration_t lifespan = eprosima::fastrtps::c_TimeInfinite;
  Duration_t heartbeat_period = kHeartbeatPeriod;  // reliable writers only
};

TopicQos QosOf(TopicId id) {
  TopicQos q;
  switch (id) {
    case TopicId::kWorldInfo:
      // State sent 10-30 times a second: only the newest per robot matters, and a
      // teammate silent for 1 s is not used (thesis), which the deadline reports.
      q.deadline = Duration_t(1, 0);
      break;
    case TopicId::kCommitment:
      // Protocol steps must arrive, in order, and none may be replaced by a newer
      // one before it was acknowledged (keep all). A step is answered at most
      // static_pass_request_wait after it was sent (R1 takes ACCEPTs that long
      // after its REQUEST; every later step has a 1 s timer), so repair goes on
      // that long and no longer: the lifespan, which also bounds what a writer
      // keeps for a crashed reader until its lease ends. Under loss each repair
      // round (heartbeat, ACKNACK, resend) may fail: heartbeats every 50 ms
      // give a step about 20 rounds inside the 1 s timers (docs/qos.md).
      // Keep-all is bounded by Fast DDS's default of 400 samples per instance:
      // far above what a protocol sends in 3 s.
      q.reliable = true;
      q.keep_all = true;
      q.lifespan = Duration_t(static_cast<long double>(
          wisdom::ToSeconds(wisdom::CommitmentTimers{}.static_pass_request_wait)));
      q.heartbeat_period = Duration_t(0, 50'000'000);
      break;
    case TopicId::kRefereeCommand:
      // The game state: a robot that joins late must get the current command.
      q.reliable = true;
      q.transient_local = true;
      q.writer_depth = 1;
      q.reader_depth = 16;
      break;
    case TopicId::kWheelVelocityCommand:
      // Set points sent every control tick: the newest wins.
      break;
    case TopicId::kKickerCommand:
      // A kick must not be lost, and a late kick must not fire: 200 ms lifespan.
      q.reliable = true;
      q.writer_depth = 4;
      q.reader_depth = 4;
      q.lifespan = Duration_t(0, 200'000'000);
      break;
    case TopicId::kBallHandlerCommand:
      // A state, not a stream: a restarted device driver gets the current one.
      q.reliable = true;
      q.transient_local = true;
      break;
    case TopicId::kOdometry:
      // Samples every tick; a short reader queue keeps bursts for integration.
      q.reader_depth = 8;
      break;
    case TopicId::kCameraFrame:
    case TopicId::kCameraDetections:
      // Only the newest image is worth processing.
      break;
    case TopicId::kSimClock:
      // A state at 100 Hz: the next tick supersedes a lost one (the clock only
      // moves on). Best effort spares every robot and the world the
      // acknowledgements of a reliable stream (a tenth of a robot's CPU).
      break;
    case TopicId::kGroundTruth: break;
    case TopicId::kNetState:
      // On change, a few times a second: every change matters to a recording,
      // and a view that joins late gets each robot's current state at once.
      q.reliable = true;
      q.transient_local = true;
      q.writer_depth = 8;
      q.reader_depth = 32;
      break;
    case TopicId::kSimTickDone:
      // A state, like the clock it answers: the newest supersedes a lost one,
      // and a robot whose world waits on it says it again (docs/sim.md).
      break;
    case TopicId::kBallPlacement:
      // Rare and each one matters (a set piece waits for its ball); volatile:
      // a simulator that starts late must not move the ball of an old one.
      q.reliable = true;
      q.writer_depth = 4;
      q.reader_depth = 4;
      break;
  }
  return q;
}

}  // namespace

dds::DataWriterQos DefaultWriterQos(TopicId id) {
  const TopicQos q = QosOf(id);
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind =
      q.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind =
      q.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = q.keep_all ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = q.writer_depth;
  qos.deadline().period = q.deadline;
  qos.lifespan().duration = q.lifespan;
  qos.reliable_writer_qos().times.heartbeatPeriod = q.heartbeat_period;
  // Samples of unbounded types (camera frames) grow the preallocated buffers.
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

dds::DataReaderQos DefaultReaderQos(TopicId id) {
  const TopicQos q = QosOf(id);
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind =
      q.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind =
      q.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = q.keep_all ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = q.reader_depth;
  qos.deadline().period = q.deadline;
  qos.lifespan().duration = q.lifespan;
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

std::string WriterProfileName(TopicId id) {
  return std::string("petrel_") + GetTopicInfo(id).short_name + "_writer";
}

std::string ReaderProfileName(TopicId id) {
  return std::string("petrel_") + GetTopicInfo(id).short_name + "_reader";
}

}  // namespace petrel::comms::internal
