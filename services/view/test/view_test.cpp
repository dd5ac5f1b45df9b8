// petrel-view's parts without a browser: the nets' drawings and their place
// map, the sample keys, and the recording feed's playback on a small file.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "feed.h"
#include "net_drawings.h"
#include "petrel/comms/topics.h"
#include "petrel/mcap/writer.h"
#include "petrel/services/message_json.h"
#include "recording_feed.h"

namespace petrel::view {
namespace {

using nlohmann::json;

const std::string kTeamNets = std::string(PETREL_SOURCE_DIR) + "/cortex/nets/team";

TEST(NetDrawingsTest, MapsEachPlaceToTheNodeTheDrawingNamesIt) {
  NetDrawings nets(kTeamNets);
  const std::optional<json> places = nets.Places("RoleAttacker");
  ASSERT_TRUE(places.has_value());
  EXPECT_EQ((*places)["net"], "RoleAttacker");
  ASSERT_FALSE((*places)["places"].empty());
  EXPECT_EQ((*places)["places"][0]["node"], "p0");
  const std::optional<std::string> svg = nets.Svg("RoleAttacker");
  ASSERT_TRUE(svg.has_value());
  // Graphviz titles every node with its dot name: the map's "node".
  for (const json& p : (*places)["places"]) {
    EXPECT_NE(svg->find("<title>" + p["node"].get<std::string>() + "</title>"), std::string::npos)
        << p.dump();
  }
  EXPECT_FALSE(nets.Svg("NoSuchNet").has_value());
  EXPECT_FALSE(nets.Places("NoSuchNet").has_value());
}

TEST(NetDrawingsTest, RefusesAFolderThatIsNot) {
  try {
    NetDrawings nets("/no/such/folder");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--nets: '/no/such/folder'"), std::string::npos)
        << e.what();
  }
}

TEST(FeedTest, KeysSamplesByTopicTeamAndRobot) {
  EXPECT_EQ(SampleKey("world_info", json{{"team", "cyan"}, {"robot", 2}}), "world_info/cyan/2");
  EXPECT_EQ(SampleKey("ground_truth", json{{"step", 1}}), "ground_truth");
  EXPECT_EQ(SampleKey("referee", json{{"robot", -1}}), "referee/-1");
}

// A recording of 2 s (log times 1 to 3 s): a WorldInfo of cyan 1 every 10 ms,
// a GOAL for cyan at 1 s into it. One file per test: ctest runs the tests of
// this binary in parallel processes, and one must not read the file another
// is writing.
std::string WriteRecording() {
  const std::string path = ::testing::TempDir() + "/view_test_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                           ".mcap";
  auto writer = mcap::Writer::Open(path, {});
  const auto info =
      writer->AddChannel(0, "petrel/team/cyan/WorldInfo", "json",
                         {{"dds_topic", comms::GetTopicInfo(comms::TopicId::kWorldInfo).name}});
  const auto referee =
      writer->AddChannel(0, comms::GetTopicInfo(comms::TopicId::kRefereeCommand).name, "json");
  std::uint32_t sequence = 0;
  auto write = [&](std::uint16_t c, std::uint64_t t, const json& j) {
    const std::string text = j.dump();
    writer->Write(c, ++sequence, t, t, reinterpret_cast<const std::uint8_t*>(text.data()),
                  text.size());
  };
  for (std::uint64_t ms = 0; ms <= 2000; ms += 10) {
    wisdom::WorldInfo w;
    w.team = "cyan";
    w.robot = 1;
    w.pose = {static_cast<double>(ms) / 1000.0, 0.0, 0.0};
    write(info, 1'000'000'000 + ms * 1'000'000, w);
  }
  wisdom::RefereeCommand goal;
  goal.command = wisdom::RefereeCommandKind::kGoal;
  goal.target_team = "cyan";
  write(referee, 2'000'000'000, goal);
  writer->Close();
  return path;
}

// What a client heard, with a wait for a condition on it.
class Client {
 public:
  SendFn Send() {
    return [this](std::shared_ptr<const std::string> text) {
      std::lock_guard<std::mutex> lock(mutex_);
      messages_.push_back(json::parse(*text));
      cv_.notify_all();
    };
  }
  template <typename Pred>
  bool WaitFor(Pred pred) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, std::chrono::seconds(5), [&] { return pred(messages_); });
  }
  std::vector<json> messages() {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<json> messages_;
};

TEST(RecordingFeedTest, ThinsWorldInfoAndSeeksToThePresent) {
  RecordingFeed feed(WriteRecording(), nullptr, 20.0);
  EXPECT_EQ(feed.size(), 41u + 1u);  // 201 WorldInfo at 20 Hz, and the goal
  Client client;
  auto subscription = feed.Subscribe(client.Send());
  subscription->OnControl({{"type", "pause"}});
  subscription->OnControl({{"type", "seek"}, {"t_ns", 3'500'000'000}});  // beyond the end
  ASSERT_TRUE(client.WaitFor([](const std::vector<json>& m) {
    return !m.empty() && m.back().value("type", "") == "time" &&
           m.back()["t_ns"] == 3'000'000'000 && !m.back()["playing"].get<bool>();
  })) << client.messages().back().dump();
  const std::vector<json> m = client.messages();
  EXPECT_EQ(m.front()["type"], "hello");
  EXPECT_EQ(m.front()["mode"], "recording");
  EXPECT_EQ(m.front()["start_ns"], 1'000'000'000);
  EXPECT_EQ(m.front()["end_ns"], 3'000'000'000);
  // After the last reset: the goal, then the newest WorldInfo (pose x 2.0).
  std::size_t reset = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i].value("type", "") == "reset") reset = i;
  }
  ASSERT_GT(reset, 0u);
  ASSERT_GE(m.size(), reset + 3);
  EXPECT_EQ(m[reset + 1]["topic"], "referee");
  EXPECT_EQ(m[reset + 1]["sample"]["command"], "GOAL");
  EXPECT_EQ(m[reset + 2]["topic"], "world_info");
  EXPECT_DOUBLE_EQ(m[reset + 2]["sample"]["pose"][0].get<double>(), 2.0);
}

TEST(RecordingFeedTest, RefusesBadControlMessagesNamingTheField) {
  RecordingFeed feed(WriteRecording(), nullptr, 20.0);
  Client client;
  auto subscription = feed.Subscribe(client.Send());
  EXPECT_THROW(subscription->OnControl({{"type", "seek"}, {"t_ns", "soon"}}),
               std::invalid_argument);
  EXPECT_THROW(subscription->OnControl({{"type", "speed"}, {"value", -1}}), std::invalid_argument);
  EXPECT_THROW(subscription->OnControl({{"type", "rewind"}}), std::invalid_argument);
  feed.Stop();
}

TEST(RecordingFeedTest, RefusesAFileThatIsNotMcap) {
  const std::string path = ::testing::TempDir() + "/view_test_not.mcap";
  { std::ofstream(path) << "hello"; }
  try {
    RecordingFeed feed(path, nullptr, 20.0);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--mcap " + path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace petrel::view
