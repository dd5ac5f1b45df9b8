// petrel::mcap on real files under <build>/test-output/mcap_test: round trips,
// chunking, order, files cut at any byte, corrupt files, FormatInfo.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "petrel/mcap/reader.h"
#include "petrel/mcap/writer.h"

namespace petrel::mcap {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string dir = std::string(PETREL_BINARY_DIR) + "/test-output/mcap_test/" +
                    info->test_suite_name() + "." + info->name();
  fs::create_directories(dir);
  return dir + "/" + name;
}

std::vector<std::uint8_t> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteAll(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

std::vector<std::uint8_t> Payload(std::uint32_t i) {
  const std::string s = "payload " + std::to_string(i) + std::string(i % 17, '#');
  return {s.begin(), s.end()};
}

void Put(Writer& w, std::uint16_t channel, std::uint32_t seq, std::uint64_t time) {
  const std::vector<std::uint8_t> p = Payload(seq);
  w.Write(channel, seq, time, time + 1, p.data(), p.size());
}

std::vector<Message> All(const Reader& r, std::uint64_t start = 0, std::uint64_t end = UINT64_MAX,
                         const std::set<std::uint16_t>* channels = nullptr) {
  std::vector<Message> out;
  r.ForEach(
      [&](const Message& m) {
        out.push_back(m);
        return true;
      },
      start, end, channels);
  return out;
}

class McapRoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(McapRoundTrip, WritesAndReadsBackEverything) {
  const std::string path = TempPath(std::string("file-") + CompressionName(GetParam()) + ".mcap");
  WriterOptions options;
  options.compression = GetParam();
  options.chunk_bytes = 4096;
  {
    auto w = Writer::Open(path, options);
    const auto s = w->AddSchema("petrel/Pose", "jsonschema", "{}");
    const auto a = w->AddChannel(s, "/pose", "json", {{"robot", "2"}, {"team", "cyan"}});
    const auto b = w->AddChannel(0, "/raw", "bytes");
    for (std::uint32_t i = 0; i < 300; ++i) Put(*w, i % 3 == 0 ? b : a, i, 1000 + i * 10);
    const Writer::Stats st = w->stats();
    EXPECT_EQ(st.messages, 300u);
    EXPECT_EQ(st.per_channel.at(a), 200u);
    EXPECT_EQ(st.per_channel.at(b), 100u);
    w->Close();
    w->Close();  // idempotent
    EXPECT_EQ(w->stats().bytes_written, fs::file_size(path));
    EXPECT_GT(w->stats().chunks, 1u);
  }
  auto r = Reader::Open(path);
  EXPECT_FALSE(r->truncated());
  EXPECT_EQ(r->library(), "petrel");
  EXPECT_EQ(r->profile(), "");
  ASSERT_EQ(r->schemas().size(), 1u);
  EXPECT_EQ(r->schemas().at(1).name, "petrel/Pose");
  EXPECT_EQ(r->schemas().at(1).encoding, "jsonschema");
  EXPECT_EQ(r->schemas().at(1).data, "{}");
  ASSERT_EQ(r->channels().size(), 2u);
  EXPECT_EQ(r->channels().at(1).topic, "/pose");
  EXPECT_EQ(r->channels().at(1).schema_id, 1);
  EXPECT_EQ(r->channels().at(1).message_encoding, "json");
  EXPECT_EQ(r->channels().at(1).metadata.at("team"), "cyan");
  EXPECT_EQ(r->channels().at(2).schema_id, 0);
  const Reader::Info info = r->info();
  EXPECT_EQ(info.messages, 300u);
  EXPECT_EQ(info.start_time, 1000u);
  EXPECT_EQ(info.end_time, 1000u + 299 * 10);
  EXPECT_EQ(info.per_channel.at(1), 200u);
  EXPECT_EQ(info.per_channel.at(2), 100u);
  EXPECT_EQ(info.compression, CompressionName(GetParam()));
  const std::vector<Message> got = All(*r);
  ASSERT_EQ(got.size(), 300u);
  for (std::uint32_t i = 0; i < 300; ++i) {
    EXPECT_EQ(got[i].sequence, i);
    EXPECT_EQ(got[i].channel_id, i % 3 == 0 ? 2 : 1);
    EXPECT_EQ(got[i].log_time, 1000u + i * 10);
    EXPECT_EQ(got[i].publish_time, 1001u + i * 10);
    EXPECT_EQ(got[i].data, Payload(i));
  }
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapRoundTrip,
                         ::testing::Values(Compression::kNone, Compression::kZstd,
                                           Compression::kLz4),
                         [](const auto& p) {
                           return std::string(
                               p.param == Compression::kNone ? "none" : CompressionName(p.param));
                         });

TEST(McapChunks, CloseBySize) {
  const std::string path = TempPath("size.mcap");
  WriterOptions options;
  options.chunk_bytes = 1000;
  std::uint64_t chunks = 0;
  {
    auto w = Writer::Open(path, options);
    const auto c = w->AddChannel(0, "/a", "bytes");
    const std::vector<std::uint8_t> blob(100, 7);
    // 31 bytes of Message record framing + 100 of data: 8 per chunk of 1000.
    for (std::uint32_t i = 0; i < 80; ++i) w->Write(c, i, i, i, blob.data(), blob.size());
    w->Close();
    chunks = w->stats().chunks;
  }
  EXPECT_EQ(chunks, 10u);
  auto r = Reader::Open(path);
  EXPECT_EQ(r->info().chunks, chunks);
  EXPECT_EQ(All(*r).size(), 80u);
}

TEST(McapChunks, CloseByDuration) {
  const std::string path = TempPath("duration.mcap");
  WriterOptions options;
  options.chunk_max_duration_ns = 1'000'000'000;
  {
    auto w = Writer::Open(path, options);
    const auto c = w->AddChannel(0, "/a", "bytes");
    // 10 s at 10 Hz: a chunk spans 0..1 s, closes at the 11th message.
    for (std::uint32_t i = 0; i < 100; ++i) Put(*w, c, i, std::uint64_t{i} * 100'000'000);
    w->Close();
    EXPECT_EQ(w->stats().chunks, 10u);
  }
  auto r = Reader::Open(path);
  EXPECT_EQ(r->info().chunks, 10u);
  EXPECT_EQ(r->info().chunks_by_compression.at("zstd"), 10u);
  EXPECT_EQ(All(*r).size(), 100u);
}

TEST(McapOrder, LogTimeOrderAcrossOutOfOrderWritesTiesInFileOrder) {
  const std::string path = TempPath("order.mcap");
  WriterOptions options;
  options.chunk_bytes = 600;  // many chunks whose time ranges overlap
  std::mt19937 rng(7);
  std::vector<std::uint64_t> times;
  {
    auto w = Writer::Open(path, options);
    const auto a = w->AddChannel(0, "/a", "bytes");
    const auto b = w->AddChannel(0, "/b", "bytes");
    for (std::uint32_t i = 0; i < 2000; ++i) {
      const std::uint64_t t = 1000 + i / 4 * 3 + rng() % 200;  // drifts up, jitters back
      times.push_back(t);
      Put(*w, i % 2 ? a : b, i, t);
    }
  }
  auto r = Reader::Open(path);
  EXPECT_GT(r->info().chunks, 20u);
  const std::vector<Message> got = All(*r);
  ASSERT_EQ(got.size(), 2000u);
  for (std::size_t i = 1; i < got.size(); ++i) {
    ASSERT_LE(got[i - 1].log_time, got[i].log_time) << i;
    if (got[i - 1].log_time == got[i].log_time) {
      ASSERT_LT(got[i - 1].sequence, got[i].sequence) << "ties in file order, at " << i;
    }
    EXPECT_EQ(got[i].log_time, times[got[i].sequence]);
  }

  // [start, end) and a channel set pick exactly those, still in order.
  const std::set<std::uint16_t> only_a{1};
  const std::vector<Message> some = All(*r, 1500, 2000, &only_a);
  const auto want = static_cast<std::size_t>(std::count_if(got.begin(), got.end(), [](auto& m) {
    return m.log_time >= 1500 && m.log_time < 2000 && m.channel_id == 1;
  }));
  EXPECT_EQ(some.size(), want);
  EXPECT_GT(want, 0u);
  EXPECT_TRUE(std::is_sorted(some.begin(), some.end(),
                             [](auto& x, auto& y) { return x.log_time < y.log_time; }));

  // The callback stops the walk.
  int calls = 0;
  r->ForEach([&](const Message&) { return ++calls < 5; });
  EXPECT_EQ(calls, 5);
}

std::uint64_t Le64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{b[at + i]} << (8 * i);
  return v;
}

TEST(McapTruncated, EveryCutYieldsTheMessagesOfTheCompleteChunks) {
  const std::string path = TempPath("full.mcap");
  WriterOptions options;
  options.compression = Compression::kLz4;
  options.chunk_bytes = std::size_t{1} << 30;  // chunks end at Flush only
  options.chunk_max_duration_ns = 0;
  std::vector<std::uint64_t> flushed_at;  // file size after each Flush
  std::vector<std::uint32_t> messages_at;
  std::uint64_t header_end = 0;
  {
    auto w = Writer::Open(path, options);
    header_end = w->stats().bytes_written;
    const auto s = w->AddSchema("S", "jsonschema", "{}");
    std::vector<std::uint16_t> ch{w->AddChannel(s, "/a", "json")};
    std::uint32_t seq = 0;
    for (int chunk = 0; chunk < 12; ++chunk) {
      if (chunk % 4 == 0) ch.push_back(w->AddChannel(s, "/n" + std::to_string(chunk), "json"));
      for (int i = 0; i < 5 + chunk; ++i, ++seq) Put(*w, ch[seq % ch.size()], seq, seq * 10);
      w->Flush();
      flushed_at.push_back(w->stats().bytes_written);
      messages_at.push_back(seq);
      EXPECT_EQ(fs::file_size(path), flushed_at.back()) << "Flush hands every byte to the kernel";
    }
  }
  const std::vector<std::uint8_t> bytes = ReadAll(path);
  // Where each chunk record ends (chunk k starts where Flush k-1 left the file).
  std::vector<std::uint64_t> chunk_end;
  for (std::size_t k = 0; k < flushed_at.size(); ++k) {
    const std::uint64_t start = k == 0 ? header_end : flushed_at[k - 1];
    ASSERT_EQ(bytes[start], 0x06);
    chunk_end.push_back(start + 9 + Le64(bytes, start + 1));
  }
  std::vector<std::uint64_t> cuts;
  for (std::uint64_t c = 8; c < bytes.size(); c += 97) cuts.push_back(c);
  for (std::uint64_t c : flushed_at) cuts.push_back(c);
  for (std::uint64_t c : chunk_end) cuts.insert(cuts.end(), {c - 1, c, c + 1});
  const std::string cut_path = TempPath("cut.mcap");
  for (std::uint64_t cut : cuts) {
    SCOPED_TRACE("cut at " + std::to_string(cut) + " of " + std::to_string(bytes.size()));
    WriteAll(cut_path, bytes.data(), cut);
    std::unique_ptr<Reader> r;
    ASSERT_NO_THROW(r = Reader::Open(cut_path));
    EXPECT_TRUE(r->truncated());
    std::size_t complete = 0;
    while (complete < chunk_end.size() && chunk_end[complete] <= cut) ++complete;
    const std::uint32_t want = complete == 0 ? 0 : messages_at[complete - 1];
    EXPECT_EQ(r->info().messages, want);
    EXPECT_EQ(r->info().chunks, complete);
    const std::vector<Message> got = All(*r);
    ASSERT_EQ(got.size(), want);
    for (std::uint32_t i = 0; i < want; ++i) {
      ASSERT_EQ(got[i].sequence, i);
      ASSERT_EQ(got[i].data, Payload(i));
      ASSERT_EQ(r->channels().count(got[i].channel_id), 1u) << "every channel is known";
    }
    if (cut >= header_end) {
      EXPECT_EQ(r->library(), "petrel");
    }
  }
  // Shorter than the magic: not a file we can read.
  WriteAll(cut_path, bytes.data(), 5);
  EXPECT_THROW(Reader::Open(cut_path), std::runtime_error);
  // The whole file: read through its summary.
  auto whole = Reader::Open(path);
  EXPECT_FALSE(whole->truncated());
  EXPECT_EQ(whole->info().messages, messages_at.back());
  EXPECT_EQ(whole->channels().size(), 4u);
}

TEST(McapTruncated, SigkillAfterFlushLosesNothingWrittenBefore) {
  const std::string path = TempPath("killed.mcap");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto w = Writer::Open(path, {});
    const auto c = w->AddChannel(0, "/a", "text");
    for (std::uint32_t i = 0; i < 40; ++i) Put(*w, c, i, i);
    w->Flush();
    for (std::uint32_t i = 40; i < 50; ++i) Put(*w, c, i, i);  // in the open chunk: lost
    std::raise(SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  auto r = Reader::Open(path);
  EXPECT_TRUE(r->truncated());
  EXPECT_EQ(r->info().messages, 40u);
  EXPECT_EQ(r->channels().at(1).topic, "/a");
  EXPECT_EQ(All(*r).size(), 40u);
}

TEST(McapErrors, NotMcapNamesThePathAndWhatWasFound) {
  const std::string path = TempPath("notes.txt");
  std::ofstream(path) << "hello, this is text\n";
  try {
    Reader::Open(path);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("not an MCAP file"));
    EXPECT_THAT(e.what(), HasSubstr("\\x68\\x65\\x6c\\x6c"));  // "hell"
  }
  try {
    Reader::Open(path + ".missing");
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ".missing"));
    EXPECT_THAT(e.what(), HasSubstr("No such file"));
  }
  try {
    Writer::Open(TempPath("no-such-dir/x.mcap"), {});
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no-such-dir/x.mcap"));
    EXPECT_THAT(e.what(), HasSubstr("No such file or directory"));
  }
}

TEST(McapErrors, CorruptChunkCrcNamesTheChunkOffset) {
  const std::string path = TempPath("corrupt.mcap");
  WriterOptions options;
  options.compression = Compression::kNone;
  {
    auto w = Writer::Open(path, options);
    const auto c = w->AddChannel(0, "/a", "text");
    const std::string text = "MARKER-to-damage";
    w->Write(c, 0, 5, 5, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  }
  std::vector<std::uint8_t> bytes = ReadAll(path);
  const std::string marker = "MARKER";
  const auto at = std::search(bytes.begin(), bytes.end(), marker.begin(), marker.end());
  ASSERT_NE(at, bytes.end());
  *at = 'X';
  WriteAll(path, bytes.data(), bytes.size());
  auto r = Reader::Open(path);  // the summary is intact
  try {
    All(*r);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("CRC mismatch"));
    EXPECT_THAT(e.what(), HasSubstr("Chunk at offset "));
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
  // Without the summary, Open scans the chunk and finds the damage itself.
  WriteAll(path, bytes.data(), bytes.size() - 40);
  EXPECT_THROW(Reader::Open(path), std::runtime_error);
}

TEST(McapErrors, CorruptRecordLengthNamesTheOffsetAndWhatWasExpected) {
  const std::string path = TempPath("badlength.mcap");
  {
    auto w = Writer::Open(path, {});
    const auto c = w->AddChannel(0, "/a", "text");
    Put(*w, c, 0, 1);
  }
  std::vector<std::uint8_t> bytes = ReadAll(path);
  // The Header's content length (offset 9) claims one byte less: its library
  // string no longer fits.
  bytes[9] -= 1;
  WriteAll(path, bytes.data(), bytes.size());
  try {
    Reader::Open(path);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("Header record at offset 8"));
    EXPECT_THAT(e.what(), HasSubstr("expected string of 6 bytes"));
  }
}

TEST(McapFormat, UnknownRecordsAreSkipped) {
  const std::string path = TempPath("private.mcap");
  std::uint64_t header_end = 0, first_flush = 0;
  {
    auto w = Writer::Open(path, {});
    header_end = w->stats().bytes_written;
    const auto c = w->AddChannel(0, "/a", "text");
    for (std::uint32_t i = 0; i < 3; ++i) Put(*w, c, i, i);
    w->Flush();
    first_flush = w->stats().bytes_written;
  }
  const std::vector<std::uint8_t> bytes = ReadAll(path);
  // Header, a private record (opcode 0x80, 5 bytes), the first chunk; no summary.
  std::vector<std::uint8_t> edited(bytes.begin(), bytes.begin() + header_end);
  const std::vector<std::uint8_t> private_record{0x80, 5, 0,   0,   0,   0,   0,
                                                 0,    0, 'h', 'e', 'l', 'l', 'o'};
  edited.insert(edited.end(), private_record.begin(), private_record.end());
  edited.insert(edited.end(), bytes.begin() + header_end, bytes.begin() + first_flush);
  WriteAll(path, edited.data(), edited.size());
  auto r = Reader::Open(path);
  EXPECT_TRUE(r->truncated());
  EXPECT_EQ(All(*r).size(), 3u);
}

TEST(McapFormat, FormatInfoSaysWhatMcapInfoSays) {
  const std::string path = TempPath("info.mcap");
  {
    WriterOptions options;
    options.chunk_max_duration_ns = 500'000'000;
    auto w = Writer::Open(path, options);
    const auto s = w->AddSchema("petrel/Pose", "jsonschema", "{}");
    const auto a = w->AddChannel(s, "/pose", "json");
    const auto b = w->AddChannel(0, "/log", "text");
    const std::uint64_t t0 = 1'700'000'000'000'000'000ULL;
    for (std::uint32_t i = 0; i <= 20; ++i) Put(*w, a, i, t0 + i * 100'000'000ULL);  // 10 Hz
    Put(*w, b, 99, t0 + 1);
  }
  auto r = Reader::Open(path);
  const std::string text = FormatInfo(*r, path);
  EXPECT_THAT(text, HasSubstr("path: " + path + "\n"));
  EXPECT_THAT(text, HasSubstr("library: petrel\n"));
  EXPECT_THAT(text, HasSubstr("profile: \n"));
  EXPECT_THAT(text, HasSubstr("messages: 22\n"));
  EXPECT_THAT(text, HasSubstr("duration: 2.000000000s\n"));
  EXPECT_THAT(text, HasSubstr("start: 2023-11-14T22:13:20.000000000Z (1700000000.000000000)\n"));
  EXPECT_THAT(text, HasSubstr("end: 2023-11-14T22:13:22.000000000Z (1700000002.000000000)\n"));
  const std::string chunks = std::to_string(r->info().chunks);
  EXPECT_THAT(text, HasSubstr("compression:\n\tzstd: [" + chunks + "/" + chunks + " chunks]\n"));
  EXPECT_THAT(text, HasSubstr("chunks: " + chunks + "\n"));
  EXPECT_THAT(text,
              HasSubstr("\t(1) /pose  21 msgs (10.50 Hz) : petrel/Pose [jsonschema] [json]\n"));
  EXPECT_THAT(text, HasSubstr("\t(2) /log  1 msgs (0.50 Hz) : <no schema> [text]\n"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("truncated")));
}

}  // namespace
}  // namespace petrel::mcap
