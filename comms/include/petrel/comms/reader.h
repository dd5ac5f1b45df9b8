#pragma once
/// @file
/// A typed reader of one topic.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace petrel::comms {

class Wakeup;

/// What a reader has seen, for tests and diagnostics.
struct ReaderStats {
  std::uint64_t received = 0;         ///< samples DDS delivered
  std::uint64_t dropped = 0;          ///< of those, dropped by fault injection
  std::uint64_t delivered = 0;        ///< handed to the application (Take or listener)
  std::uint64_t overflowed = 0;       ///< discarded because the queue was full (oldest first)
  std::uint64_t deadline_missed = 0;  ///< DDS deadline misses (topics with a deadline)
  /// Of the received, dropped because they failed the checks on arrival (an
  /// enum out of range, a string or sequence over its bound, a robot outside
  /// the team, a non-finite number, a stamp far ahead; docs/comms.md).
  std::uint64_t rejected = 0;
};

/// Receives samples of T. Created by Participant::CreateReader.
///
/// Two ways to consume: poll the queue with Take()/TakeLatest() (the control
/// loop's way; fault-injected delays apply), or SetListener() to be called on
/// the DDS thread as samples arrive (lowest latency; delays cannot apply).
/// Thread-safe.
template <typename T>
class Reader {
 public:
  /// Samples kept in the queue before the oldest are discarded (counted in stats).
  static constexpr std::size_t kQueueCapacity = 4096;

  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Moves every sample that is due (received, not dropped, injected delay
  /// passed) to the end of @p out, oldest first; returns how many.
  std::size_t Take(std::vector<T>* out);
  /// The newest due sample, discarding older due ones; nullopt if none.
  std::optional<T> TakeLatest();
  /// Samples due now (queued, injected delay passed), not taken yet.
  std::size_t Pending() const;
  /// Blocks until a sample is due or @p timeout passes (real time). True if due.
  bool WaitForData(std::chrono::milliseconds timeout);
  /// Blocks until DDS has delivered at least @p count samples in all (counted
  /// before fault injection, as stats().received) or @p timeout passes.
  bool WaitForReceived(std::uint64_t count, std::chrono::milliseconds timeout);
  /// Calls @p listener on the DDS thread for every sample that survives fault
  /// injection, instead of queueing it. Pass nullptr to go back to queueing.
  /// @throws std::logic_error if the topic has an injected delay.
  void SetListener(std::function<void(const T&)> listener);
  /// Raises @p wakeup whenever samples arrive (after they are queued; a
  /// sample with an injected delay is queued, not yet due, when it rings).
  /// Nullable: nullptr stops it. @pre @p wakeup outlives its use here.
  void SetWakeup(Wakeup* wakeup);
  /// Number of writers currently matched.
  int matched_writers() const;
  /// Blocks until at least @p count writers are matched or @p timeout passes.
  bool WaitForWriters(int count, std::chrono::milliseconds timeout) const;
  ReaderStats stats() const;
  /// Samples dropped by the checks on arrival (stats().rejected).
  std::uint64_t rejected() const;
  /// The DDS topic name.
  const std::string& topic_name() const;

  struct Impl;
  explicit Reader(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::comms
