#pragma once
// The byte level of MCAP, shared by the Writer and the Reader: opcodes, the
// magic, one little-endian encoder and one bounds-checked decoder of record
// fields, CRC32 and the chunk compressions.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "petrel/mcap/types.h"

namespace petrel::mcap::format {

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr std::size_t kMagicSize = sizeof(kMagic);
inline constexpr std::size_t kRecordPrefix = 1 + 8;  // opcode + content length
inline constexpr std::size_t kFooterContent = 8 + 8 + 4;

// Appends fields little-endian to a byte buffer. Record() frames what its
// callback appends as one record (opcode, length, content).
class Encoder {
 public:
  explicit Encoder(std::vector<std::uint8_t>& out) : out_(out) {}
  void U8(std::uint8_t v) { out_.push_back(v); }
  void U16(std::uint16_t v) { Le(v, 2); }
  void U32(std::uint32_t v) { Le(v, 4); }
  void U64(std::uint64_t v) { Le(v, 8); }
  void Bytes(const void* data, std::size_t size);
  void String(const std::string& s);  // uint32 length + bytes
  void StringMap(const std::map<std::string, std::string>& m);
  template <typename Fn>
  void Record(Op op, Fn&& content) {
    U8(op);
    const std::size_t at = out_.size();
    U64(0);
    content(*this);
    PatchU64(at, out_.size() - at - 8);
  }
  std::size_t size() const { return out_.size(); }
  void PatchU32(std::size_t at, std::uint32_t v);
  void PatchU64(std::size_t at, std::uint64_t v);

 private:
  void Le(std::uint64_t v, int bytes);
  std::vector<std::uint8_t>& out_;
};

void EncodeSchema(Encoder& e, const Schema& s);
void EncodeChannel(Encoder& e, const Channel& c);

// Reads fields from [data, data + size); `base` is the file offset of data[0]
// (or of the chunk's records) so every error names where it happened.
// Throws std::runtime_error "<what> at offset N: expected ...".
class Decoder {
 public:
  Decoder(const std::uint8_t* data, std::size_t size, std::uint64_t base, std::string what)
      : p_(data), size_(size), base_(base), what_(std::move(what)) {}
  std::uint8_t U8();
  std::uint16_t U16();
  std::uint32_t U32();
  std::uint64_t U64();
  std::string String();
  std::map<std::string, std::string> StringMap();
  const std::uint8_t* Take(std::size_t n, const char* field);
  std::size_t remaining() const { return size_ - pos_; }
  std::uint64_t offset() const { return base_ + pos_; }
  [[noreturn]] void Fail(const std::string& expected) const;

 private:
  std::uint64_t Le(int bytes, const char* field);
  const std::uint8_t* p_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::uint64_t base_;
  std::string what_;
};

Schema DecodeSchema(Decoder& d);
Channel DecodeChannel(Decoder& d);

// CRC-32 (IEEE, as zlib): crc = Crc32(crc, bytes) continues a running CRC; start at 0.
std::uint32_t Crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

// Compresses records (kZstd: a zstd frame, kLz4: an LZ4 frame, kNone: a copy).
std::vector<std::uint8_t> Compress(Compression c, const std::vector<std::uint8_t>& in);
// Decompresses a chunk's records named `name` ("", "zstd", "lz4") to exactly
// `uncompressed_size` bytes; throws std::runtime_error naming `where` otherwise.
std::vector<std::uint8_t> Decompress(const std::string& name, const std::uint8_t* in,
                                     std::size_t size, std::uint64_t uncompressed_size,
                                     const std::string& where);

}  // namespace petrel::mcap::format
