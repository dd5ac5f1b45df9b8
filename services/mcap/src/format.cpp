#include "format.h"

#include <array>
#include <cstring>
#include <stdexcept>

#include <lz4frame.h>
#include <zstd.h>

namespace petrel::mcap {

const char* CompressionName(Compression compression) {
  switch (compression) {
    case Compression::kZstd: return "zstd";
    case Compression::kLz4: return "lz4";
    case Compression::kNone: break;
  }
  return "";
}

namespace format {

void Encoder::Le(std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void Encoder::Bytes(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  out_.insert(out_.end(), p, p + size);
}

void Encoder::String(const std::string& s) {
  U32(static_cast<std::uint32_t>(s.size()));
  Bytes(s.data(), s.size());
}

void Encoder::StringMap(const std::map<std::string, std::string>& m) {
  const std::size_t at = out_.size();
  U32(0);
  for (const auto& [k, v] : m) {
    String(k);
    String(v);
  }
  PatchU32(at, static_cast<std::uint32_t>(out_.size() - at - 4));
}

void Encoder::PatchU32(std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out_[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void Encoder::PatchU64(std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out_[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void EncodeSchema(Encoder& e, const Schema& s) {
  e.Record(kSchema, [&](Encoder& r) {
    r.U16(s.id);
    r.String(s.name);
    r.String(s.encoding);
    r.String(s.data);  // uint32-prefixed bytes: the same framing as a String
  });
}

void EncodeChannel(Encoder& e, const Channel& c) {
  e.Record(kChannel, [&](Encoder& r) {
    r.U16(c.id);
    r.U16(c.schema_id);
    r.String(c.topic);
    r.String(c.message_encoding);
    r.StringMap(c.metadata);
  });
}

void Decoder::Fail(const std::string& expected) const {
  throw std::runtime_error(what_ + " at offset " + std::to_string(offset()) + ": expected " +
                           expected);
}

const std::uint8_t* Decoder::Take(std::size_t n, const char* field) {
  if (n > remaining()) {
    Fail(std::string(field) + " of " + std::to_string(n) + " bytes, but the record has " +
         std::to_string(remaining()) + " left");
  }
  const std::uint8_t* at = p_ + pos_;
  pos_ += n;
  return at;
}

std::uint64_t Decoder::Le(int bytes, const char* field) {
  const std::uint8_t* at = Take(static_cast<std::size_t>(bytes), field);
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(at[i]) << (8 * i);
  return v;
}

std::uint8_t Decoder::U8() {
  return static_cast<std::uint8_t>(Le(1, "uint8"));
}
std::uint16_t Decoder::U16() {
  return static_cast<std::uint16_t>(Le(2, "uint16"));
}
std::uint32_t Decoder::U32() {
  return static_cast<std::uint32_t>(Le(4, "uint32"));
}
std::uint64_t Decoder::U64() {
  return Le(8, "uint64");
}

std::string Decoder::String() {
  const std::uint32_t n = U32();
  const std::uint8_t* at = Take(n, "string");
  return std::string(reinterpret_cast<const char*>(at), n);
}

std::map<std::string, std::string> Decoder::StringMap() {
  const std::uint32_t n = U32();
  Decoder inner(Take(n, "map"), n, offset() - n, what_);
  std::map<std::string, std::string> m;
  while (inner.remaining() > 0) {
    std::string k = inner.String();
    m[std::move(k)] = inner.String();
  }
  return m;
}

Schema DecodeSchema(Decoder& d) {
  Schema s;
  s.id = d.U16();
  s.name = d.String();
  s.encoding = d.String();
  s.data = d.String();
  return s;
}

Channel DecodeChannel(Decoder& d) {
  Channel c;
  c.id = d.U16();
  c.schema_id = d.U16();
  c.topic = d.String();
  c.message_encoding = d.String();
  c.metadata = d.StringMap();
  return c;
}

namespace {
std::array<std::uint32_t, 256> MakeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
}  // namespace

std::uint32_t Crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = MakeCrcTable();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

std::vector<std::uint8_t> Compress(Compression c, const std::vector<std::uint8_t>& in) {
  std::vector<std::uint8_t> out;
  switch (c) {
    case Compression::kNone: return in;
    case Compression::kZstd: {
      out.resize(ZSTD_compressBound(in.size()));
      const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 3);
      if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
      out.resize(n);
      return out;
    }
    case Compression::kLz4: {
      LZ4F_preferences_t prefs{};
      prefs.frameInfo.contentSize = in.size();
      out.resize(LZ4F_compressFrameBound(in.size(), &prefs));
      const std::size_t n =
          LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), &prefs);
      if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
      out.resize(n);
      return out;
    }
  }
  return out;
}

std::vector<std::uint8_t> Decompress(const std::string& name, const std::uint8_t* in,
                                     std::size_t size, std::uint64_t uncompressed_size,
                                     const std::string& where) {
  std::vector<std::uint8_t> out(uncompressed_size);
  auto fail = [&](const std::string& why) -> std::runtime_error {
    return std::runtime_error(where + ": " + name + " records do not decompress to " +
                              std::to_string(uncompressed_size) + " bytes: " + why);
  };
  if (name.empty()) {
    if (size != uncompressed_size) throw fail("the sizes differ");
    if (size > 0) std::memcpy(out.data(), in, size);
  } else if (name == "zstd") {
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), in, size);
    if (ZSTD_isError(n)) throw fail(ZSTD_getErrorName(n));
    if (n != uncompressed_size) throw fail("got " + std::to_string(n));
  } else if (name == "lz4") {
    LZ4F_dctx* dctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&dctx, LZ4F_VERSION))) {
      throw fail("no lz4 context");
    }
    std::size_t in_pos = 0;
    std::size_t out_pos = 0;
    std::size_t hint = 1;
    while (hint != 0 && in_pos < size) {
      std::size_t out_n = out.size() - out_pos;
      std::size_t in_n = size - in_pos;
      hint = LZ4F_decompress(dctx, out.data() + out_pos, &out_n, in + in_pos, &in_n, nullptr);
      if (LZ4F_isError(hint)) {
        LZ4F_freeDecompressionContext(dctx);
        throw fail(LZ4F_getErrorName(hint));
      }
      in_pos += in_n;
      out_pos += out_n;
      if (in_n == 0 && out_n == 0) break;  // no progress: output full or input stuck
    }
    LZ4F_freeDecompressionContext(dctx);
    if (hint != 0) throw fail("the frame is incomplete");
    if (out_pos != uncompressed_size) throw fail("got " + std::to_string(out_pos));
  } else {
    throw std::runtime_error(where + ": unknown compression \"" + name + "\"");
  }
  return out;
}

}  // namespace format
}  // namespace petrel::mcap
