#pragma once
// The records of an MCAP file (https://mcap.dev/spec) that Petrel writes and
// reads, as plain values shared by the Writer and the Reader.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace petrel::mcap {

// How a chunk's records are stored; the names in the file are "", "zstd", "lz4".
enum class Compression { kNone, kZstd, kLz4 };

// The name the file uses for a compression ("" for none).
const char* CompressionName(Compression compression);

struct Schema {
  std::uint16_t id = 0;  // 1.. (0 means "no schema" in a Channel)
  std::string name;
  std::string encoding;  // e.g. "ros2msg", "jsonschema", "" (none)
  std::string data;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // e.g. "cdr", "json"
  std::map<std::string, std::string> metadata;
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;  // ns, the time the recorder got it; the order of the file
  std::uint64_t publish_time = 0;
  std::vector<std::uint8_t> data;
};

}  // namespace petrel::mcap
