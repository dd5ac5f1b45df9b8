// Multi-process tests of the team bus: real petrel-bus processes and real Fast
// DDS on loopback, each test on its own domain (tests/support/.../domains.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "petrel/comms/participant.h"
#include "petrel/services/message_json.h"
#include "petrel/testing/domains.h"
#include "petrel/testing/sample_messages.h"
#include "petrel/testing/subprocess.h"

namespace petrel {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::BinPath;
using testing::Subprocess;
namespace domains = testing::domains;

std::vector<std::string> Bus(int domain, const std::string& team, int robot,
                             std::vector<std::string> rest,
                             const std::string& transport = "loopback") {
  std::vector<std::string> argv = {BinPath("petrel-bus"),
                                   "--domain",
                                   std::to_string(domain),
                                   "--team",
                                   team,
                                   "--robot",
                                   std::to_string(robot),
                                   "--transport",
                                   transport};
  argv.insert(argv.end(), rest.begin(), rest.end());
  return argv;
}

comms::ParticipantConfig Config(int domain, const std::string& team, int robot) {
  comms::ParticipantConfig c;
  c.domain_id = domain;
  c.team = team;
  c.robot = robot;
  return c;
}

// The "sample" of the next JSON line about @p topic, or nullopt.
std::optional<json> NextSample(Subprocess* child, const std::string& topic,
                               std::chrono::milliseconds timeout) {
  while (auto line = child->WaitForLine("\"topic\"", timeout)) {
    const json j = json::parse(*line);
    if (j.at("topic") == topic) return j.at("sample");
  }
  return std::nullopt;
}

//----------------------------------------------------------------------------
// Every topic type crosses from this process to a relay process and back.

template <typename T>
void ExpectCrosses(comms::Participant* in, comms::Participant* out) {
  SCOPED_TRACE(comms::GetTopicInfo(comms::TopicOf<T>::kId).name);
  auto writer = in->CreateWriter<T>();
  auto reader = out->CreateReader<T>();
  ASSERT_TRUE(writer->WaitForReaders(1, 30s)) << "relay's reader never matched";
  ASSERT_TRUE(reader->WaitForWriters(1, 30s)) << "relay's writer never matched";
  const T sent = testing::Sample<T>(2);
  // Best-effort topics may lose a sample while the relay's own matching
  // completes: send until one comes back, at most 50 times.
  for (int attempt = 0; attempt < 50; ++attempt) {
    writer->Write(sent);
    if (reader->WaitForData(200ms)) break;
  }
  const std::optional<T> got = reader->TakeLatest();
  ASSERT_TRUE(got.has_value()) << "nothing came back";
  EXPECT_TRUE(*got == sent) << "the sample changed on the way";
}

TEST(BusProcessesTest, EveryTopicTypeCrossesProcesses) {
  Subprocess relay(Bus(domains::kEveryTopicIn, "ping", 1,
                       {"relay", "--to-domain", std::to_string(domains::kEveryTopicOut)}));
  ASSERT_TRUE(relay.WaitForLine("ready", 30s));
  auto in = comms::Participant::Create(Config(domains::kEveryTopicIn, "ping", 1));
  auto out = comms::Participant::Create(Config(domains::kEveryTopicOut, "ping", 1));
  ExpectCrosses<wisdom::WorldInfo>(in.get(), out.get());
  ExpectCrosses<wisdom::CommitmentMessage>(in.get(), out.get());
  ExpectCrosses<wisdom::RefereeCommand>(in.get(), out.get());
  ExpectCrosses<wisdom::WheelVelocityCommand>(in.get(), out.get());
  ExpectCrosses<wisdom::KickerCommand>(in.get(), out.get());
  ExpectCrosses<wisdom::BallHandlerCommand>(in.get(), out.get());
  ExpectCrosses<wisdom::OdometryReading>(in.get(), out.get());
  ExpectCrosses<wisdom::CameraFrame>(in.get(), out.get());
  ExpectCrosses<wisdom::CameraDetections>(in.get(), out.get());
  ExpectCrosses<comms::SimClockTick>(in.get(), out.get());
  ExpectCrosses<comms::GroundTruth>(in.get(), out.get());
  ExpectCrosses<wisdom::NetStateMessage>(in.get(), out.get());
  ExpectCrosses<comms::BallPlacement>(in.get(), out.get());
  ExpectCrosses<comms::SimTickDone>(in.get(), out.get());
}

//----------------------------------------------------------------------------

TEST(BusProcessesTest, LateJoinerReceivesTheLastRefereeCommand) {
  auto box = comms::Participant::Create(Config(domains::kLateJoiner, "refbox", 0));
  auto writer = box->CreateWriter<wisdom::RefereeCommand>();
  wisdom::RefereeCommand stop;
  stop.command = wisdom::RefereeCommandKind::kStop;
  stop.sequence = 1;
  writer->Write(stop);
  wisdom::RefereeCommand freekick;
  freekick.command = wisdom::RefereeCommandKind::kFreeKick;
  freekick.target_team = "cyan";
  freekick.sequence = 2;
  writer->Write(freekick);
  // The robot starts after both commands were sent.
  Subprocess robot(Bus(domains::kLateJoiner, "cyan", 3,
                       {"listen", "--topic", "referee", "--count", "1", "--timeout", "30"}));
  const auto sample = NextSample(&robot, "referee", 30s);
  ASSERT_TRUE(sample.has_value());
  // Reliable and in order: had the first command been kept, it would come first.
  EXPECT_EQ(sample->at("command"), "FREEKICK");
  EXPECT_EQ(sample->at("target_team"), "cyan");
  EXPECT_EQ(sample->at("sequence"), 2);
  EXPECT_EQ(robot.Wait(10s), 0);
}

//----------------------------------------------------------------------------

TEST(BusProcessesTest, FiveRobotsWorldInfoArriveKeyedAndDistinct) {
  auto coach = comms::Participant::Create(Config(domains::kFiveRobots, "cyan", 0));
  auto reader = coach->CreateReader<wisdom::WorldInfo>();
  std::vector<std::unique_ptr<Subprocess>> robots;
  for (int r = 1; r <= 5; ++r) {
    const json info = {{"team", "cyan"},
                       {"robot", r},
                       {"pose", {r, -r, 0.1 * r}},
                       {"behavior", "Behavior" + std::to_string(r)},
                       {"has_ball", r == 3}};
    robots.push_back(std::make_unique<Subprocess>(
        Bus(domains::kFiveRobots, "cyan", r,
            {"publish", "world_info", "--json", info.dump(), "--count", "400", "--rate", "40",
             "--wait-readers", "1", "--increment-sequence"})));
  }
  std::map<int, std::vector<wisdom::WorldInfo>> by_robot;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  auto enough = [&] {
    if (by_robot.size() < 5) return false;
    for (const auto& [r, v] : by_robot) {
      if (v.size() < 10) return false;
    }
    return true;
  };
  while (!enough() && std::chrono::steady_clock::now() < deadline) {
    if (!reader->WaitForData(1s)) continue;
    std::vector<wisdom::WorldInfo> batch;
    reader->Take(&batch);
    for (auto& w : batch) by_robot[w.robot].push_back(w);
  }
  ASSERT_TRUE(enough()) << "robots heard: " << by_robot.size();
  EXPECT_EQ(by_robot.size(), 5u);
  for (const auto& [r, samples] : by_robot) {
    std::uint64_t last_sequence = 0;
    for (const auto& w : samples) {
      // Each instance carries its own robot's data, never another's.
      EXPECT_EQ(w.team, "cyan");
      EXPECT_EQ(w.pose, (wisdom::Pose2D{1.0 * r, -1.0 * r, 0.1 * r}));
      EXPECT_EQ(w.behavior, "Behavior" + std::to_string(r));
      EXPECT_EQ(w.has_ball, r == 3);
      EXPECT_GT(w.sequence, last_sequence) << "robot " << r << " out of order";
      last_sequence = w.sequence;
    }
  }
}

//----------------------------------------------------------------------------

TEST(BusProcessesTest, TwoTeamsOnOneDomainStayApart) {
  std::vector<std::unique_ptr<Subprocess>> publishers;
  for (const std::string team : {"cyan", "magenta"}) {
    // Same robot number in both teams: only the partition tells them apart.
    publishers.push_back(std::make_unique<Subprocess>(
        Bus(domains::kTwoTeams, team, 1,
            {"publish", "world_info", "--json", json{{"team", team}, {"robot", 1}}.dump(),
             "--count", "400", "--rate", "40", "--wait-readers", "1"})));
    publishers.push_back(std::make_unique<Subprocess>(
        Bus(domains::kTwoTeams, team, 1,
            {"publish", "commitment", "--json",
             json{{"team", team}, {"sender", 1}, {"kind", "REQUEST"}}.dump(), "--count", "400",
             "--rate", "40", "--wait-readers", "1"})));
  }
  for (const std::string team : {"cyan", "magenta"}) {
    SCOPED_TRACE(team);
    auto p = comms::Participant::Create(Config(domains::kTwoTeams, team, 2));
    auto world = p->CreateReader<wisdom::WorldInfo>();
    auto commitments = p->CreateReader<wisdom::CommitmentMessage>();
    ASSERT_TRUE(world->WaitForReceived(10, 60s));
    ASSERT_TRUE(commitments->WaitForReceived(10, 60s));
    std::vector<wisdom::WorldInfo> infos;
    world->Take(&infos);
    std::vector<wisdom::CommitmentMessage> messages;
    commitments->Take(&messages);
    for (const auto& w : infos) EXPECT_EQ(w.team, team);
    for (const auto& m : messages) EXPECT_EQ(m.team, team);
    // Discovery itself respects the partition: only our team's writer matched.
    EXPECT_EQ(world->matched_writers(), 1);
    EXPECT_EQ(commitments->matched_writers(), 1);
  }
}

//----------------------------------------------------------------------------

TEST(BusProcessesTest, LossHookDropsTheAskedFractionDeterministically) {
  constexpr int kCount = 2000;
  constexpr double kFraction = 0.3;
  constexpr std::uint64_t kSeed = 11;
  comms::ParticipantConfig config = Config(domains::kLossHook, "cyan", 1);
  config.faults.seed = kSeed;
  config.faults.AddFromString("commitment=0.3");
  auto robot = comms::Participant::Create(config);
  auto reader = robot->CreateReader<wisdom::CommitmentMessage>();
  auto world = robot->CreateReader<wisdom::WorldInfo>();  // no fault configured for it

  Subprocess sender(Bus(domains::kLossHook, "cyan", 2,
                        {"publish", "commitment", "--json",
                         json{{"team", "cyan"}, {"sender", 2}, {"kind", "ACCEPT"}}.dump(),
                         "--count", std::to_string(kCount), "--rate", "1000", "--wait-readers", "1",
                         "--increment-sequence", "--linger", "10"}));
  ASSERT_TRUE(sender.WaitForLine("published", 60s));
  // Reliable and in order: every sample arrives, so all kCount pass the hook.
  ASSERT_TRUE(reader->WaitForReceived(kCount, 30s)) << reader->stats().received;
  std::vector<wisdom::CommitmentMessage> delivered;
  reader->Take(&delivered);
  const comms::ReaderStats stats = reader->stats();
  EXPECT_EQ(stats.received, static_cast<std::uint64_t>(kCount));
  EXPECT_EQ(stats.dropped + stats.delivered, stats.received);
  // Within 4.5 standard deviations of the asked fraction ...
  const double sigma = std::sqrt(kCount * kFraction * (1 - kFraction));
  EXPECT_NEAR(static_cast<double>(stats.dropped), kCount * kFraction, 4.5 * sigma);
  // ... and exactly the samples the seeded decider picks.
  comms::LossDecider replay(kFraction, kSeed, "petrel/Commitment", 1);
  std::vector<std::uint64_t> expected;
  for (int i = 1; i <= kCount; ++i) {
    if (!replay.Drop()) expected.push_back(static_cast<std::uint64_t>(i));
  }
  std::vector<std::uint64_t> got;
  for (const auto& m : delivered) got.push_back(m.sequence);
  EXPECT_EQ(got, expected);
  EXPECT_EQ(world->stats().dropped, 0u);
}

//----------------------------------------------------------------------------

// Fast DDS 2.9.1 can spin forever in its heartbeat thread when a reliable
// writer with samples in its history is deleted while a heartbeat goes out
// (eProsima/Fast-DDS#4076, fixed in later releases); with a 100 ms heartbeat
// the benchmark hit it. Writers empty their history before deletion; this
// tears reliable writers down under traffic to a reader in another process.
TEST(BusProcessesTest, ReliableWritersTearDownUnderTraffic) {
  Subprocess reader(Bus(domains::kWriterTeardown, "cyan", 2, {"listen", "--topic", "commitment"},
                        "udp-loopback"));
  ASSERT_TRUE(reader.WaitForLine("ready", 30s));
  comms::ParticipantConfig config = Config(domains::kWriterTeardown, "cyan", 1);
  config.transport = comms::Transport::kUdpLoopback;
  auto sender = comms::Participant::Create(config);
  auto message = testing::Sample<wisdom::CommitmentMessage>();
  for (int round = 0; round < 40; ++round) {
    auto writer = sender->CreateWriter<wisdom::CommitmentMessage>();
    ASSERT_TRUE(writer->WaitForReaders(1, 30s));
    for (int i = 0; i < 200; ++i) {
      message.sequence = static_cast<std::uint64_t>(round * 1000 + i);
      writer->Write(message);
    }
  }  // each writer is deleted with unacknowledged samples and heartbeats due
  ASSERT_TRUE(reader.WaitForLine("\"topic\"", 30s));
}

//----------------------------------------------------------------------------
// Transports: every one a service can pick carries samples between processes.

// (transport, domain, XML profile file under the source tree or empty)
class TransportTest : public ::testing::TestWithParam<std::tuple<std::string, int, std::string>> {};

TEST_P(TransportTest, CarriesWorldInfoBetweenProcesses) {
  const auto& [transport, domain, profile] = GetParam();
  std::map<std::string, std::string> env;
  if (!profile.empty()) {
    env["FASTRTPS_DEFAULT_PROFILES_FILE"] = std::string(PETREL_SOURCE_DIR) + "/" + profile;
  }
  Subprocess listener(
      Bus(domain, "cyan", 2, {"listen", "--topic", "world_info", "--count", "1", "--timeout", "30"},
          transport),
      env);
  ASSERT_TRUE(listener.WaitForLine("ready", 30s));
  Subprocess sender(Bus(domain, "cyan", 1,
                        {"publish", "world_info", "--json",
                         json{{"team", "cyan"}, {"robot", 1}, {"role", transport}}.dump(),
                         "--count", "100", "--rate", "20", "--wait-readers", "1"},
                        transport),
                    env);
  const auto sample = NextSample(&listener, "world_info", 30s);
  ASSERT_TRUE(sample.has_value());
  EXPECT_EQ(sample->at("role"), transport);
}

INSTANTIATE_TEST_SUITE_P(
    Transports, TransportTest,
    ::testing::Values(std::make_tuple("shm", domains::kSharedMemoryOnly, ""),
                      std::make_tuple("udp-loopback", domains::kUdpLoopbackOnly, ""),
                      // The deploy profile gives a working participant on its own.
                      std::make_tuple("profile", domains::kDeployProfile,
                                      "deploy/profiles/petrel-loopback.xml")),
    [](const auto& param_info) {
      std::string name = std::get<0>(param_info.param);
      for (char& c : name) {
        if (c == '-') c = '_';
      }
      return name;
    });

//----------------------------------------------------------------------------

TEST(BusProcessesTest, DiscoveryServerConnectsClientsNamedByEnvironment) {
  const std::string port = std::to_string(21000 + domains::kDiscoveryServer);
  const std::string address = "127.0.0.1:" + port;
  Subprocess server({"fastdds", "discovery", "-i", "0", "-l", "127.0.0.1", "-p", port});
  ASSERT_TRUE(server.WaitForLine("Server is running", 30s));
  // The publisher learns the server from ROS_DISCOVERY_SERVER, as on a robot.
  Subprocess sender(
      Bus(domains::kDiscoveryServer, "cyan", 1,
          {"publish", "world_info", "--json", json{{"team", "cyan"}, {"robot", 1}}.dump(),
           "--count", "200", "--rate", "20", "--wait-readers", "1"},
          "udp-loopback"),
      {{"ROS_DISCOVERY_SERVER", address}});
  comms::ParticipantConfig config = Config(domains::kDiscoveryServer, "cyan", 2);
  config.transport = comms::Transport::kUdpLoopback;
  config.discovery = comms::Discovery::kServer;
  config.discovery_servers = address;
  auto client = comms::Participant::Create(config);
  auto reader = client->CreateReader<wisdom::WorldInfo>();
  ASSERT_TRUE(reader->WaitForData(30s));
  EXPECT_EQ(reader->TakeLatest()->robot, 1);
}

//----------------------------------------------------------------------------

TEST(BusProcessesTest, XmlProfileFromTheEnvironmentReplacesTopicQos) {
  const std::string profile =
      std::string(PETREL_SOURCE_DIR) + "/tests/comms/profiles/transient_world_info.xml";
  const std::map<std::string, std::string> env = {{"FASTRTPS_DEFAULT_PROFILES_FILE", profile}};
  Subprocess sender(Bus(domains::kXmlProfile, "cyan", 1,
                        {"publish", "world_info", "--json",
                         json{{"team", "cyan"}, {"robot", 1}, {"role", "kept"}}.dump(), "--count",
                         "1", "--linger", "60"}),
                    env);
  ASSERT_TRUE(sender.WaitForLine("published", 30s));
  // A late joiner without the profile gets nothing: the built-in QoS is volatile.
  Subprocess plain(Bus(domains::kXmlProfile, "cyan", 3,
                       {"listen", "--topic", "world_info", "--count", "1", "--timeout", "3"}));
  // A late joiner with the profile gets the sample sent before it existed.
  Subprocess late(Bus(domains::kXmlProfile, "cyan", 2,
                      {"listen", "--topic", "world_info", "--count", "1", "--timeout", "30"}),
                  env);
  const auto sample = NextSample(&late, "world_info", 30s);
  ASSERT_TRUE(sample.has_value());
  EXPECT_EQ(sample->at("role"), "kept");
  EXPECT_EQ(plain.Wait(30s), 1) << "the volatile late joiner should have timed out";
}

TEST(BusProcessesTest, ProfileFilesLoadOrFailNamingTheFile) {
  const std::string dir = std::string(PETREL_SOURCE_DIR);
  for (const char* file :
       {"/deploy/profiles/petrel-loopback.xml", "/deploy/profiles/petrel-wifi-discovery-client.xml",
        "/deploy/profiles/petrel-discovery-server.xml",
        "/tests/comms/profiles/transient_world_info.xml"}) {
    SCOPED_TRACE(file);
    Subprocess check({BinPath("petrel-bus"), "check-profile", dir + file});
    EXPECT_EQ(check.Wait(30s), 0);
  }
  Subprocess broken(
      {BinPath("petrel-bus"), "check-profile", dir + "/tests/comms/profiles/broken.xml"});
  EXPECT_EQ(broken.Wait(30s), 2);
}

}  // namespace
}  // namespace petrel
