#pragma once
// Round-trip latency through the team bus and through raw Fast DDS, measured
// the same way: a pinger writes on one partition, an echo process answers on
// another, the pinger waits for its own sequence number to come back.

#include <chrono>
#include <functional>
#include <memory>
#include <string>

namespace petrel::bench {

enum class Payload { kWorldInfo, kCommitment };
enum class Wire { kSharedMemory, kUdpLoopback };

const char* PayloadName(Payload p);
const char* WireName(Wire w);

class Pinger {
 public:
  virtual ~Pinger() = default;
  // Blocks until the echo is matched both ways (discovery), at most @p timeout.
  virtual bool WaitMatched(std::chrono::milliseconds timeout) = 0;
  // One round trip; its duration in microseconds, or a negative number if the
  // answer did not come within @p timeout (a best-effort sample was lost).
  virtual double RoundTrip(std::chrono::milliseconds timeout) = 0;
};

// @p security: a directory of deploy/security/make-pki.sh made with --replay
// (pinger and echo are its "replay" identity: they talk on partitions "ping"
// and "pong" no robot's grant covers; what a message costs depends on the
// governance's topic rule, which is the robots'); "" for none.
std::unique_ptr<Pinger> MakeRawPinger(Payload payload, Wire wire, int domain);
std::unique_ptr<Pinger> MakeBusPinger(Payload payload, Wire wire, int domain,
                                      const std::string& security = "");

// Answers pings (on DDS threads) until @p wait_until_stopped returns.
void RunRawEcho(Payload payload, Wire wire, int domain,
                const std::function<void()>& wait_until_stopped);
void RunBusEcho(Payload payload, Wire wire, int domain, const std::string& security,
                const std::function<void()>& wait_until_stopped);

}  // namespace petrel::bench
