#pragma once
/// @file
/// Wakeup: a signal that readers raise when a sample arrives, so that one loop
/// can sleep until the next periodic deadline or the first arrival on any of
/// several topics, whichever comes first (a robot decides a referee command or
/// a commitment message at once, not up to a control period later).

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace petrel::comms {

class Wakeup {
 public:
  Wakeup() = default;
  Wakeup(const Wakeup&) = delete;
  Wakeup& operator=(const Wakeup&) = delete;

  /// Raises the signal (from any thread, e.g. the DDS thread of a reader).
  void Notify() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = true;
    }
    cv_.notify_all();
  }
  /// Blocks until the signal was raised since the last wait that returned
  /// true, or @p deadline (the machine's steady clock) passes. Lowers it.
  /// @return true if woken by the signal.
  bool WaitUntil(std::chrono::steady_clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    const bool woken = cv_.wait_until(lock, deadline, [&] { return pending_; });
    pending_ = false;
    return woken;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false;
};

}  // namespace petrel::comms
