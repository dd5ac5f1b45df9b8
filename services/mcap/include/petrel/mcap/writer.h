#pragma once
// Writes an indexed, chunked MCAP file. Schema and Channel records go into the
// chunk of the first message that uses them, so every complete chunk of a file
// cut short by a crash names its channels (or an earlier chunk does).

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "petrel/mcap/types.h"

namespace petrel::mcap {

struct WriterOptions {
  std::string profile;  // Header.profile; "" (no well-known profile)
  std::string library = "petrel";
  Compression compression = Compression::kZstd;
  // A chunk is closed when its uncompressed records reach this size...
  std::size_t chunk_bytes = 1 << 20;
  // ...or when its messages' log times span this much: bounds what a crash loses.
  // 0 or less: no duration limit.
  std::int64_t chunk_max_duration_ns = 1'000'000'000;
};

// Not thread-safe; one Writer per file.
class Writer {
 public:
  // Creates (truncates) `path` and writes the magic and the Header.
  // Throws std::runtime_error naming the path and the errno text.
  static std::unique_ptr<Writer> Open(const std::string& path, const WriterOptions& options);

  // Calls Close(); errors are swallowed (call Close() to see them).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Registers a schema; returns its id (1, 2, ...). Written before its first use.
  std::uint16_t AddSchema(std::string name, std::string encoding, std::string data);
  // Registers a channel; schema_id is 0 or an id from AddSchema (else
  // std::invalid_argument). Returns its id (1, 2, ...).
  std::uint16_t AddChannel(std::uint16_t schema_id, std::string topic, std::string message_encoding,
                           std::map<std::string, std::string> metadata = {});
  // Appends a message to the open chunk (log times may go backwards; readers
  // sort). Closes the chunk when the options' size or duration is reached.
  // Throws std::invalid_argument for an unknown channel, std::runtime_error on
  // a write error or after Close().
  void Write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
             std::uint64_t publish_time, const std::uint8_t* data, std::size_t size);
  // Ends the open chunk (Chunk + its MessageIndex records) and hands the bytes
  // to the kernel (fflush, no fsync): a SIGKILL afterwards loses nothing
  // written before. A power cut may.
  void Flush();
  // Ends the file: open chunk, DataEnd, the summary (Schemas, Channels,
  // Statistics, ChunkIndexes), SummaryOffsets, Footer, magic. Idempotent.
  // Throws std::runtime_error on a write error.
  void Close();

  struct Stats {
    std::uint64_t messages = 0;
    std::uint64_t bytes_written = 0;  // bytes in the file so far
    std::uint64_t chunks = 0;         // chunks written (not the open one)
    std::map<std::uint16_t, std::uint64_t> per_channel;
  };
  Stats stats() const;

 private:
  struct Impl;
  explicit Writer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::mcap
