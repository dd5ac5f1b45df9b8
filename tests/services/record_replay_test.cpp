// petrel-record and petrel-replay as processes on a simulated match (simworld,
// two petrel-robot --sim, petrel-refbox): what the file holds (read with
// petrel::mcap and with @mcap/core + Foxglove's omgidl decoder), a replay
// recorded again compares equal sample for sample, SIGINT closes the file and
// SIGKILL leaves its complete chunks readable.
#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "petrel/mcap/reader.h"
#include "petrel/testing/domains.h"
#include "petrel/testing/subprocess.h"

namespace petrel {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::BinPath;
using testing::Subprocess;

std::string OutDir() {
  const std::string dir = std::string(PETREL_BINARY_DIR) + "/test-output/record_replay_test";
  std::filesystem::create_directories(dir);
  return dir;
}

// One robot per team in the MuJoCo world, the referee starting play at 1 s.
class SimMatch {
 public:
  explicit SimMatch(int domain) {
    const std::string d = std::to_string(domain);
    const std::string script = OutDir() + "/game-" + d + ".txt";
    std::ofstream(script) << "0.0 WELCOME\n0.3 STOP\n0.6 KICKOFF cyan\n1.0 START\n60.0 STOP\n";
    const std::map<std::string, std::string> env{{"PETREL_TRANSPORT", "shm"}};
    world_ = std::make_unique<Subprocess>(
        std::vector<std::string>{BinPath("simworld"), "--per-team", "1", "--camera", "synthetic",
                                 "--rtf", "1", "--transport", "shm", "--seconds", "120", "--domain",
                                 d},
        env);
    for (const char* team : {"cyan", "magenta"}) {
      robots_.push_back(std::make_unique<Subprocess>(
          std::vector<std::string>{BinPath("petrel-robot"), "--sim", "--domain", d, "--team", team,
                                   "--robot", "0", "--start-pose", "-2.0,0.5,0", "--team-size", "1",
                                   "--goalkeeper", "1", "--report", "1"},
          env));
    }
    for (auto& r : robots_) EXPECT_TRUE(r->WaitForLine("\"event\":\"status\"", 60s));
    referee_ = std::make_unique<Subprocess>(
        std::vector<std::string>{BinPath("petrel-refbox"), "--domain", d, "--script", script,
                                 "--wait-for", "2", "--wait-s", "60"},
        env);  // once both robots hear it: a late reader gets only the newest command
  }

 private:
  std::unique_ptr<Subprocess> world_;
  std::vector<std::unique_ptr<Subprocess>> robots_;
  std::unique_ptr<Subprocess> referee_;
};

std::unique_ptr<Subprocess> Record(int domain, const std::string& out,
                                   std::vector<std::string> extra = {}) {
  std::vector<std::string> argv{BinPath("petrel-record"),
                                "--domain",
                                std::to_string(domain),
                                "--transport",
                                "shm",
                                "--out",
                                out,
                                "--progress",
                                "0"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  auto p = std::make_unique<Subprocess>(argv);
  EXPECT_TRUE(p->WaitForLine("\"event\":\"ready\"", 30s));
  return p;
}

// Every message of a recording by MCAP topic: (publish time, bytes), sorted.
using Samples =
    std::map<std::string, std::vector<std::pair<std::uint64_t, std::vector<std::uint8_t>>>>;
Samples ReadSamples(const std::string& path) {
  const auto reader = mcap::Reader::Open(path);
  Samples out;
  reader->ForEach([&](const mcap::Message& m) {
    out[reader->channels().at(m.channel_id).topic].emplace_back(m.publish_time, m.data);
    return true;
  });
  for (auto& [topic, v] : out) std::sort(v.begin(), v.end());
  return out;
}

std::uint64_t CountOn(const mcap::Reader& reader, const std::string& topic) {
  std::uint64_t n = 0;
  for (const auto& [id, count] : reader.info().per_channel) {
    if (reader.channels().at(id).topic == topic) n += count;
  }
  return n;
}

// The recording of a match, made once for the tests below.
class RecordReplayTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    match_file_ = OutDir() + "/match.mcap";
    SimMatch match(testing::domains::kRecordMatch);
    auto recorder = Record(testing::domains::kRecordMatch, match_file_, {"--duration", "8"});
    const auto closed = recorder->WaitForLine("\"event\":\"closed\"", 60s);
    ASSERT_TRUE(closed.has_value());
    ASSERT_EQ(recorder->Wait(10s), 0);
    recorded_ = !::testing::Test::HasFailure();
  }
  // A failed recording fails every test (gtest would only skip them).
  void SetUp() override { ASSERT_TRUE(recorded_) << "the match was not recorded (see above)"; }
  static std::string match_file_;
  static bool recorded_;
};
std::string RecordReplayTest::match_file_;
bool RecordReplayTest::recorded_ = false;

TEST_F(RecordReplayTest, TheFileHoldsEveryPartitionsTopicsWithSchemasAndWriters) {
  const auto reader = mcap::Reader::Open(match_file_);
  EXPECT_FALSE(reader->truncated());
  for (const char* topic :
       {"petrel/team/cyan/WorldInfo", "petrel/team/magenta/WorldInfo", "petrel/team/cyan/NetState",
        "petrel/team/magenta/NetState", "petrel/referee/RefereeCommand", "petrel/sim/GroundTruth",
        "petrel/sim/SimClock", "petrel/robot/cyan/0/Odometry"}) {
    EXPECT_GT(CountOn(*reader, topic), 0u) << topic;
  }
  EXPECT_GT(CountOn(*reader, "petrel/team/cyan/NetState"), 2u);  // the nets moved once play began
  for (const auto& [id, s] : reader->schemas()) {
    EXPECT_EQ(s.encoding, "omgidl");
    EXPECT_NE(s.data.find("module petrel"), std::string::npos) << s.name;
    EXPECT_EQ(s.data.find("#include"), std::string::npos) << s.name;  // self-contained
  }
  for (const auto& [id, c] : reader->channels()) {
    EXPECT_EQ(c.message_encoding, "cdr");
    EXPECT_FALSE(c.metadata.at("writer_guid").empty()) << c.topic;
    EXPECT_EQ(c.topic.rfind(c.metadata.at("partition") + "/", 0), 0u) << c.topic;
  }
  // Log time = receive time, publish time = the writer's stamp: both in this epoch.
  reader->ForEach([&](const mcap::Message& m) {
    EXPECT_GT(m.log_time, 1'600'000'000'000'000'000ull);
    EXPECT_GT(m.publish_time, 1'600'000'000'000'000'000ull);
    return false;
  });
}

TEST_F(RecordReplayTest, AnIndependentReaderDecodesEveryMessage) {
  const std::string modules = std::string(PETREL_SOURCE_DIR) + "/tests/js/node_modules";
  if (system("node --version > /dev/null 2>&1") != 0 ||
      !std::filesystem::exists(modules + "/@mcap/core") ||
      !std::filesystem::exists(modules + "/@foxglove/omgidl-serialization")) {
    GTEST_SKIP() << "node or tests/js/node_modules missing: run scripts/install-deps.sh";
  }
  Subprocess check({"node", std::string(PETREL_SOURCE_DIR) + "/tests/js/check-mcap.mjs",
                    match_file_, "--decode"});
  const auto line = check.ReadLine(120s);
  ASSERT_TRUE(line.has_value());
  ASSERT_EQ(check.Wait(30s), 0);
  const json got = json::parse(*line);
  const auto reader = mcap::Reader::Open(match_file_);
  EXPECT_TRUE(got.at("indexed").get<bool>());
  EXPECT_TRUE(got.at("time_ordered").get<bool>());
  EXPECT_EQ(got.at("messages").get<std::uint64_t>(), reader->info().messages);
  EXPECT_EQ(got.at("decoded").get<std::uint64_t>(), reader->info().messages);
  EXPECT_TRUE(got.at("decode_errors").empty()) << got.at("decode_errors").dump();
  EXPECT_EQ(got.at("channels").size(), reader->channels().size());
  EXPECT_EQ(got.at("schemas").size(), reader->schemas().size());
  for (const json& s : got.at("schemas")) EXPECT_EQ(s.at("encoding"), "omgidl") << s.dump();
  for (const json& c : got.at("channels")) {
    EXPECT_EQ(c.at("message_encoding"), "cdr");
    std::uint64_t ours = 0;
    for (const auto& [id, count] : reader->info().per_channel) {
      if (reader->channels().at(id).metadata.at("writer_guid") ==
          c.at("metadata").at("writer_guid").get<std::string>()) {
        ours = count;
      }
    }
    EXPECT_EQ(c.at("messages").get<std::uint64_t>(), ours) << c.at("topic");
  }
  const json& info = got.at("first").at("petrel/team/magenta/WorldInfo");
  EXPECT_EQ(info.at("team"), "magenta");
  const json& nets = got.at("first").at("petrel/team/cyan/NetState").at("nets");
  ASSERT_FALSE(nets.empty());
  EXPECT_FALSE(nets.at(0).at("marked").empty());
}

TEST_F(RecordReplayTest, AReplayRecordedAgainComparesEqualSampleForSample) {
  const std::string again = OutDir() + "/replayed.mcap";
  auto recorder = Record(testing::domains::kRecordReplay, again);
  Subprocess replay({BinPath("petrel-replay"), match_file_, "--domain",
                     std::to_string(testing::domains::kRecordReplay), "--transport", "shm",
                     "--wait-readers", "1", "--rate", "1", "--linger", "1.5"});
  ASSERT_TRUE(replay.WaitForLine("\"event\":\"done\"", 60s).has_value());
  EXPECT_EQ(replay.Wait(10s), 0);
  kill(recorder->pid(), SIGINT);
  ASSERT_TRUE(recorder->WaitForLine("\"event\":\"closed\"", 30s).has_value());
  EXPECT_EQ(recorder->Wait(10s), 0);

  const Samples original = ReadSamples(match_file_);
  const Samples replayed = ReadSamples(again);
  for (const auto& [topic, samples] : original) {
    if (samples.empty()) continue;
    ASSERT_EQ(replayed.count(topic), 1u) << topic;
    EXPECT_EQ(replayed.at(topic).size(), samples.size()) << topic;
    EXPECT_TRUE(replayed.at(topic) == samples) << topic << ": the samples differ";
  }
}

TEST(RecordCrashTest, AKilledRecordersFileReadsUpToItsLastCompleteChunk) {
  SimMatch match(testing::domains::kRecordCrash);
  const std::string file = OutDir() + "/killed.mcap";
  auto recorder = Record(testing::domains::kRecordCrash, file, {"--flush-ms", "200"});
  // Samples flow for a while: wait for more than one chunk's worth (up to
  // 60 s: a loaded machine runs the match slower; the wait ends at 64 KB).
  for (int i = 0; i < 1200 && std::filesystem::file_size(file) < 64 * 1024; ++i) {
    recorder->ReadLine(50ms);  // a bounded wait (the recorder prints nothing meanwhile)
  }
  ASSERT_GE(std::filesystem::file_size(file), 64u * 1024u);
  recorder->Kill();
  const auto reader = mcap::Reader::Open(file);
  EXPECT_TRUE(reader->truncated());
  EXPECT_GT(reader->info().messages, 100u);
  EXPECT_GT(CountOn(*reader, "petrel/sim/SimClock"), 10u);
  std::uint64_t seen = 0;
  reader->ForEach([&](const mcap::Message&) {
    ++seen;
    return true;
  });
  EXPECT_EQ(seen, reader->info().messages);
}

}  // namespace
}  // namespace petrel
