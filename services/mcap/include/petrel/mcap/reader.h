#pragma once
// Reads an MCAP file: through its summary when the file is complete, by
// scanning the data section when it was cut short (a crash while recording).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "petrel/mcap/types.h"

namespace petrel::mcap {

class Reader {
 public:
  // Maps the file and reads its summary, or, without a Footer, scans the data
  // section up to the last complete record (checking each chunk's CRC).
  // Throws std::runtime_error: no such file, not MCAP (names what the first
  // bytes were), or a corrupt record (names its offset and what was expected).
  static std::unique_ptr<Reader> Open(const std::string& path);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // True when the file had no Footer/summary and was read by scanning: what it
  // holds is what the complete chunks before the cut hold.
  bool truncated() const;
  const std::string& profile() const;
  const std::string& library() const;
  const std::map<std::uint16_t, Schema>& schemas() const;
  const std::map<std::uint16_t, Channel>& channels() const;

  struct Info {
    std::uint64_t messages = 0;
    std::uint64_t start_time = 0;  // earliest log time; 0 without messages
    std::uint64_t end_time = 0;    // latest log time
    std::map<std::uint16_t, std::uint64_t> per_channel;
    std::uint64_t chunks = 0;
    std::string compression;  // of the chunks: "zstd", "lz4", "" (none), or "a,b" if mixed
    std::map<std::string, std::uint64_t> chunks_by_compression;
  };
  Info info() const;

  // Calls fn for every message with start <= log_time < end (on `channels`
  // only, when given) in log-time order, ties in file order; stops when fn
  // returns false. Decompresses one chunk at a time as the order needs it.
  // Throws std::runtime_error on a corrupt chunk (CRC, size, compression).
  void ForEach(const std::function<bool(const Message&)>& fn, std::uint64_t start = 0,
               std::uint64_t end = UINT64_MAX,
               const std::set<std::uint16_t>* channels = nullptr) const;

 private:
  struct Impl;
  explicit Reader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// What `mcap info` prints: library, profile, messages, duration, start, end,
// compression, chunks, and per channel its id, topic, messages, rate, schema
// name and encoding, message encoding. The one home of this text.
std::string FormatInfo(const Reader& reader, const std::string& path);

}  // namespace petrel::mcap
