#include "petrel/mcap/reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "format.h"

namespace petrel::mcap {

using format::Decoder;

namespace {

// A run of records that ForEach reads at once: a Chunk, or a Message record
// outside chunks (scanned files only).
struct Block {
  std::uint64_t offset = 0;  // of the record in the file
  std::uint64_t length = 0;  // of the record, prefix included
  std::uint64_t start_time = 0, end_time = 0;
  bool chunk = true;
  std::set<std::uint16_t> channels;  // empty: unknown
};

struct ChunkView {
  std::uint64_t start_time, end_time, uncompressed_size;
  std::uint32_t crc;
  std::string compression;
  const std::uint8_t* records;
  std::uint64_t records_size;
};

struct Pending {
  std::uint64_t log_time, block_offset, index;
  Message message;
};

// Orders a min-heap by log time, then file order.
bool Later(const Pending& a, const Pending& b) {
  if (a.log_time != b.log_time) return a.log_time > b.log_time;
  if (a.block_offset != b.block_offset) return a.block_offset > b.block_offset;
  return a.index > b.index;
}

std::string Printable(const std::uint8_t* p, std::size_t n) {
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += "\\x";
    s += hex[p[i] >> 4];
    s += hex[p[i] & 15];
  }
  return s;
}

Message DecodeMessage(Decoder& d) {
  Message m;
  m.channel_id = d.U16();
  m.sequence = d.U32();
  m.log_time = d.U64();
  m.publish_time = d.U64();
  const std::size_t n = d.remaining();
  const std::uint8_t* p = d.Take(n, "message data");
  m.data.assign(p, p + n);
  return m;
}

}  // namespace

struct Reader::Impl {
  std::string path;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  bool truncated = false;
  bool footer_found = false;
  std::string profile, library;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::vector<Block> blocks;
  Info info;

  ~Impl() {
    if (data != nullptr) munmap(const_cast<std::uint8_t*>(data), size);
  }

  std::string Where(std::uint64_t offset) const {
    return path + ": record at offset " + std::to_string(offset);
  }

  // The opcode and content length of the record at `offset`; false when the
  // record does not fit in the file (a file cut off there).
  bool RecordAt(std::uint64_t offset, std::uint8_t* op, std::uint64_t* length) const {
    if (offset > size || size - offset < format::kRecordPrefix) return false;
    Decoder d(data + offset, format::kRecordPrefix, offset, Where(offset));
    *op = d.U8();
    *length = d.U64();
    return *length <= size - offset - format::kRecordPrefix;
  }

  Decoder Content(std::uint64_t offset, std::uint64_t length, const char* what) const {
    return Decoder(data + offset + format::kRecordPrefix, length, offset + format::kRecordPrefix,
                   path + ": " + what + " record at offset " + std::to_string(offset));
  }

  ChunkView ParseChunk(std::uint64_t offset) const {
    std::uint8_t op = 0;
    std::uint64_t length = 0;
    if (!RecordAt(offset, &op, &length) || op != format::kChunk) {
      throw std::runtime_error(Where(offset) + ": expected a Chunk record that fits in the file");
    }
    Decoder d = Content(offset, length, "Chunk");
    ChunkView c{};
    c.start_time = d.U64();
    c.end_time = d.U64();
    c.uncompressed_size = d.U64();
    c.crc = d.U32();
    c.compression = d.String();
    c.records_size = d.U64();
    c.records = d.Take(c.records_size, "chunk records");
    return c;
  }

  std::vector<std::uint8_t> ChunkRecords(std::uint64_t offset) const {
    const ChunkView c = ParseChunk(offset);
    const std::string where = path + ": Chunk at offset " + std::to_string(offset);
    std::vector<std::uint8_t> records =
        format::Decompress(c.compression, c.records, c.records_size, c.uncompressed_size, where);
    if (c.crc != 0) {
      const std::uint32_t crc = format::Crc32(0, records.data(), records.size());
      if (crc != c.crc) {
        throw std::runtime_error(where + ": CRC mismatch: expected " + std::to_string(c.crc) +
                                 ", the records have " + std::to_string(crc));
      }
    }
    return records;
  }

  // Calls fn(op, decoder) for every record in a chunk's records; a record that
  // does not fit is corruption (the chunk's CRC was fine).
  template <typename Fn>
  void EachRecord(const std::vector<std::uint8_t>& records, std::uint64_t chunk_offset,
                  Fn&& fn) const {
    std::size_t pos = 0;
    const std::string what =
        path + ": inside the Chunk at offset " + std::to_string(chunk_offset) + ", record";
    while (pos < records.size()) {
      Decoder prefix(records.data() + pos, records.size() - pos, pos, what);
      const std::uint8_t op = prefix.U8();
      const std::uint64_t length = prefix.U64();
      Decoder content(prefix.Take(length, "record content"), length, pos + format::kRecordPrefix,
                      what);
      fn(op, content, static_cast<std::uint64_t>(pos));
      pos += format::kRecordPrefix + length;
    }
  }

  void Learn(std::uint8_t op, Decoder& d) {
    if (op == format::kSchema) {
      Schema s = format::DecodeSchema(d);
      if (s.id != 0) schemas[s.id] = std::move(s);
    } else if (op == format::kChannel) {
      Channel c = format::DecodeChannel(d);
      channels[c.id] = std::move(c);
    }
  }

  void Count(const Message& m) {
    if (info.messages == 0) {
      info.start_time = info.end_time = m.log_time;
    } else {
      info.start_time = std::min(info.start_time, m.log_time);
      info.end_time = std::max(info.end_time, m.log_time);
    }
    ++info.messages;
    ++info.per_channel[m.channel_id];
  }

  void CountChunk(const std::string& compression) {
    ++info.chunks;
    ++info.chunks_by_compression[compression];
  }

  // Reads the summary of a complete file; false when it has none to index by
  // (footer_found tells a file without an index from a file cut short).
  bool ReadSummary() {
    const std::size_t tail = format::kRecordPrefix + format::kFooterContent + format::kMagicSize;
    if (size < format::kMagicSize + tail ||
        std::memcmp(data + size - format::kMagicSize, format::kMagic, format::kMagicSize) != 0) {
      return false;
    }
    const std::uint64_t footer = size - tail;
    std::uint8_t op = 0;
    std::uint64_t length = 0;
    if (!RecordAt(footer, &op, &length) || op != format::kFooter ||
        length != format::kFooterContent) {
      return false;
    }
    footer_found = true;
    Decoder f = Content(footer, length, "Footer");
    const std::uint64_t summary_start = f.U64();
    const std::uint64_t summary_offset_start = f.U64();
    const std::uint32_t summary_crc = f.U32();
    if (summary_start == 0) return false;
    if (summary_start < format::kMagicSize || summary_start > footer) {
      throw std::runtime_error(Where(footer) + ": Footer summary_start " +
                               std::to_string(summary_start) + " is outside the file");
    }
    if (summary_crc != 0) {
      const std::uint64_t crc_end = footer + format::kRecordPrefix + 16;
      const std::uint32_t crc = format::Crc32(0, data + summary_start, crc_end - summary_start);
      if (crc != summary_crc) {
        throw std::runtime_error(path + ": summary CRC mismatch: the Footer expects " +
                                 std::to_string(summary_crc) + ", the summary has " +
                                 std::to_string(crc));
      }
    }
    const std::uint64_t summary_end =
        summary_offset_start != 0 && summary_offset_start <= footer ? summary_offset_start : footer;
    bool statistics = false;
    for (std::uint64_t at = summary_start; at < summary_end;) {
      if (!RecordAt(at, &op, &length) || at + format::kRecordPrefix + length > summary_end) {
        throw std::runtime_error(Where(at) + ": expected a summary record that ends before " +
                                 std::to_string(summary_end));
      }
      Decoder d = Content(at, length, "summary");
      if (op == format::kSchema || op == format::kChannel) {
        Learn(op, d);
      } else if (op == format::kStatistics) {
        statistics = true;
        info.messages = d.U64();
        d.U16();  // schema_count
        d.U32();  // channel_count
        d.U32();  // attachment_count
        d.U32();  // metadata_count
        d.U32();  // chunk_count: counted from the ChunkIndexes below
        info.start_time = d.U64();
        info.end_time = d.U64();
        const std::uint32_t n = d.U32();
        Decoder counts(d.Take(n, "channel_message_counts"), n, d.offset() - n, Where(at));
        while (counts.remaining() > 0) {
          const std::uint16_t channel = counts.U16();
          info.per_channel[channel] = counts.U64();
        }
      } else if (op == format::kChunkIndex) {
        Block b;
        b.start_time = d.U64();
        b.end_time = d.U64();
        b.offset = d.U64();
        b.length = d.U64();
        const std::uint32_t n = d.U32();
        Decoder offsets(d.Take(n, "message_index_offsets"), n, d.offset() - n, Where(at));
        while (offsets.remaining() > 0) {
          b.channels.insert(offsets.U16());
          offsets.U64();
        }
        d.U64();  // message_index_length
        CountChunk(d.String());
        blocks.push_back(std::move(b));
      }
      at += format::kRecordPrefix + length;
    }
    if (!statistics || (blocks.empty() && info.messages > 0)) {
      // Indexed by something we do not read (messages outside chunks): scan.
      schemas.clear();
      channels.clear();
      blocks.clear();
      info = Info{};
      return false;
    }
    return true;
  }

  // Reads the data section record by record up to DataEnd or the first record
  // cut off.
  void Scan() {
    std::uint64_t at = format::kMagicSize;
    bool first = true;
    std::uint8_t op = 0;
    std::uint64_t length = 0;
    while (RecordAt(at, &op, &length)) {
      if (first && op != format::kHeader) {
        throw std::runtime_error(Where(at) + ": expected a Header record (opcode 1), found " +
                                 std::to_string(op));
      }
      first = false;
      Decoder d = Content(at, length, "data section");
      if (op == format::kDataEnd || op == format::kFooter) return;
      if (op == format::kSchema || op == format::kChannel) {
        Learn(op, d);
      } else if (op == format::kChunk) {
        Block b;
        b.offset = at;
        b.length = format::kRecordPrefix + length;
        const ChunkView c = ParseChunk(at);
        b.start_time = c.start_time;
        b.end_time = c.end_time;
        EachRecord(ChunkRecords(at), at, [&](std::uint8_t rop, Decoder& rd, std::uint64_t) {
          if (rop == format::kMessage) {
            const Message m = DecodeMessage(rd);
            b.channels.insert(m.channel_id);
            Count(m);
          } else {
            Learn(rop, rd);
          }
        });
        CountChunk(c.compression);
        blocks.push_back(std::move(b));
      } else if (op == format::kMessage) {
        const Message m = DecodeMessage(d);
        Block b;
        b.offset = at;
        b.length = format::kRecordPrefix + length;
        b.start_time = b.end_time = m.log_time;
        b.chunk = false;
        b.channels.insert(m.channel_id);
        Count(m);
        blocks.push_back(std::move(b));
      }
      at += format::kRecordPrefix + length;
    }
  }

  void ReadHeader() {
    std::uint8_t op = 0;
    std::uint64_t length = 0;
    if (RecordAt(format::kMagicSize, &op, &length) && op == format::kHeader) {
      Decoder d = Content(format::kMagicSize, length, "Header");
      profile = d.String();
      library = d.String();
    }
  }
};

Reader::Reader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Reader::~Reader() = default;

std::unique_ptr<Reader> Reader::Open(const std::string& path) {
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("mcap: cannot open " + path + ": " + std::strerror(errno));
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw std::runtime_error("mcap: cannot stat " + path + ": " + std::strerror(e));
  }
  impl->size = static_cast<std::size_t>(st.st_size);
  std::uint8_t first[format::kMagicSize] = {};
  const ssize_t got = pread(fd, first, sizeof first, 0);
  if (got < static_cast<ssize_t>(sizeof first) ||
      std::memcmp(first, format::kMagic, format::kMagicSize) != 0) {
    ::close(fd);
    throw std::runtime_error("mcap: " + path +
                             " is not an MCAP file: expected the magic \\x89MCAP0\\r\\n, found \"" +
                             Printable(first, got > 0 ? static_cast<std::size_t>(got) : 0) +
                             "\" (" + std::to_string(impl->size) + " bytes)");
  }
  void* p = mmap(nullptr, impl->size, PROT_READ, MAP_PRIVATE, fd, 0);
  const int map_errno = errno;
  ::close(fd);
  if (p == MAP_FAILED) {
    throw std::runtime_error("mcap: cannot map " + path + ": " + std::strerror(map_errno));
  }
  impl->data = static_cast<const std::uint8_t*>(p);
  impl->ReadHeader();
  if (!impl->ReadSummary()) {
    impl->truncated = !impl->footer_found;
    impl->Scan();
  }
  std::string names;
  for (const auto& [name, count] : impl->info.chunks_by_compression) {
    names += (names.empty() ? "" : ",") + name;
  }
  impl->info.compression = names;
  std::stable_sort(impl->blocks.begin(), impl->blocks.end(), [](const Block& a, const Block& b) {
    return a.start_time != b.start_time ? a.start_time < b.start_time : a.offset < b.offset;
  });
  return std::unique_ptr<Reader>(new Reader(std::move(impl)));
}

bool Reader::truncated() const {
  return impl_->truncated;
}
const std::string& Reader::profile() const {
  return impl_->profile;
}
const std::string& Reader::library() const {
  return impl_->library;
}
const std::map<std::uint16_t, Schema>& Reader::schemas() const {
  return impl_->schemas;
}
const std::map<std::uint16_t, Channel>& Reader::channels() const {
  return impl_->channels;
}
Reader::Info Reader::info() const {
  return impl_->info;
}

void Reader::ForEach(const std::function<bool(const Message&)>& fn, std::uint64_t start,
                     std::uint64_t end, const std::set<std::uint16_t>* channels) const {
  const Impl& r = *impl_;
  std::vector<Pending> heap;
  auto wanted = [&](const Message& m) {
    return m.log_time >= start && m.log_time < end &&
           (channels == nullptr || channels->count(m.channel_id) > 0);
  };
  auto push = [&](Message m, std::uint64_t block, std::uint64_t index) {
    if (!wanted(m)) return;
    const std::uint64_t time = m.log_time;
    heap.push_back({time, block, index, std::move(m)});
    std::push_heap(heap.begin(), heap.end(), Later);
  };
  // Emits what no later block can precede; false when fn asked to stop.
  auto drain = [&](std::uint64_t before) {
    while (!heap.empty() && heap.front().log_time < before) {
      std::pop_heap(heap.begin(), heap.end(), Later);
      Pending p = std::move(heap.back());
      heap.pop_back();
      if (!fn(p.message)) return false;
    }
    return true;
  };
  for (const Block& b : r.blocks) {
    if (b.end_time < start || b.start_time >= end) continue;
    if (channels != nullptr && !b.channels.empty() &&
        std::none_of(b.channels.begin(), b.channels.end(),
                     [&](std::uint16_t c) { return channels->count(c) > 0; })) {
      continue;
    }
    if (!drain(b.start_time)) return;
    if (!b.chunk) {
      Decoder d = r.Content(b.offset, b.length - format::kRecordPrefix, "Message");
      push(DecodeMessage(d), b.offset, 0);
      continue;
    }
    r.EachRecord(r.ChunkRecords(b.offset), b.offset,
                 [&](std::uint8_t op, Decoder& d, std::uint64_t at) {
                   if (op == format::kMessage) push(DecodeMessage(d), b.offset, at);
                 });
  }
  drain(UINT64_MAX);
}

}  // namespace petrel::mcap
