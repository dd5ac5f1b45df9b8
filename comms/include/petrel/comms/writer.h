#pragma once
/// @file
/// A typed writer of one topic.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

namespace petrel::comms {

/// Publishes samples of T. Thread-safe. Created by Participant::CreateWriter.
template <typename T>
class Writer {
 public:
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Publishes @p sample. Returns false if DDS refused the sample of a
  /// best-effort topic: periodic state and commands, where the next sample
  /// replaces it (Fast DDS 2.9 refuses writes when a data-sharing reader holds
  /// every payload of the writer's pool, under load: eProsima/Fast-DDS#5411);
  /// such refusals are counted by refused().
  /// @throws CommsError if it does not fit its wire type (a string or sequence
  /// longer than the IDL bound), or DDS refuses a sample of a reliable topic.
  bool Write(const T& sample);
  /// Samples of a best-effort topic DDS refused so far.
  std::uint64_t refused() const;
  /// Number of readers currently matched.
  int matched_readers() const;
  /// Blocks until at least @p count readers are matched or @p timeout passes
  /// (real time: this waits for discovery, not for logic). True if matched.
  bool WaitForReaders(int count, std::chrono::milliseconds timeout) const;
  /// The DDS topic name.
  const std::string& topic_name() const;

  struct Impl;
  explicit Writer(std::unique_ptr<Impl> impl);

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::comms
