// petrel-referee as a process: on an empty simulated world (simworld, no
// robots) it referees a whole short match over real TCP to a client that
// stands in for a team's bridge, and simworld really moves the ball where the
// referee asks (BallPlacement over DDS, seen in the ground truth).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "petrel/comms/participant.h"
#include "petrel/refbox/protocol.h"
#include "petrel/testing/domains.h"
#include "petrel/testing/subprocess.h"

namespace petrel {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::BinPath;
using testing::Subprocess;
using K = wisdom::RefereeCommandKind;

// A team's end of the RefBox protocol, as blocking reads with a deadline.
class BoxClient {
 public:
  explicit BoxClient(int port) {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    connected_ = connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~BoxClient() { close(fd_); }
  bool connected() const { return connected_; }
  void Send(const std::string& frame) {
    const std::string bytes = frame + '\0';
    ASSERT_EQ(send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL),
              static_cast<ssize_t>(bytes.size()));
  }
  // Reads commands until END_GAME, the box closes, or the deadline.
  std::vector<wisdom::RefereeCommand> ReadUntilEndGame(std::chrono::seconds deadline) {
    std::vector<wisdom::RefereeCommand> got;
    refbox::NulFramer framer;
    const refbox::TeamAddresses teams;
    const auto until = std::chrono::steady_clock::now() + deadline;
    while (std::chrono::steady_clock::now() < until) {
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, 100) <= 0) continue;
      char buffer[4096];
      const ssize_t n = read(fd_, buffer, sizeof buffer);
      if (n <= 0) break;
      for (const std::string& f :
           framer.Feed(std::string_view(buffer, static_cast<std::size_t>(n)))) {
        got.push_back(refbox::ParseRefBoxFrame(f, teams));
        if (got.back().command == K::kEndGame) return got;
      }
    }
    return got;
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
};

// simworld with no robots on @p domain (shared memory) and a reader of its
// ground truth that has seen the first sample.
struct EmptyWorld {
  EmptyWorld(int domain, std::vector<std::string> more)
      : world([&] {
          std::vector<std::string> argv{
              BinPath("simworld"),   "--robots", "0",         "--camera", "none",
              "--transport",         "shm",      "--seconds", "300",      "--domain",
              std::to_string(domain)};
          argv.insert(argv.end(), more.begin(), more.end());
          return argv;
        }()),
        participant([&] {
          comms::ParticipantConfig pc;
          pc.domain_id = domain;
          pc.transport = comms::Transport::kSharedMemory;
          pc.name = "referee_process_test";
          return comms::Participant::Create(pc);
        }()),
        truth(participant->CreateReader<comms::GroundTruth>()) {}
  Subprocess world;
  std::unique_ptr<comms::Participant> participant;
  std::unique_ptr<comms::Reader<comms::GroundTruth>> truth;
};

TEST(RefereeProcessTest, RefereesAShortMatchOverTcpAndHasTheWorldPlaceTheBall) {
  const std::string d = std::to_string(testing::domains::kRefereeProcess);
  EmptyWorld w(testing::domains::kRefereeProcess, {"--ball", "3,2", "--rtf", "4"});
  auto& truth = w.truth;
  ASSERT_TRUE(truth->WaitForData(30000ms)) << "simworld publishes no ground truth";
  const auto first = truth->TakeLatest();
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->ball.position[0], 3.0, 0.05);

  Subprocess referee({BinPath("petrel-referee"),
                      "--domain",
                      d,
                      "--transport",
                      "shm",
                      "--listen",
                      "0",
                      "--bind",
                      "127.0.0.1",
                      "--half-s",
                      "4",
                      "--half-time-s",
                      "1",
                      "--stop-s",
                      "0.2",
                      "--setup-s",
                      "1",
                      "--set-piece-s",
                      "1",
                      "--stuck-s",
                      "2",
                      "--wait-clients",
                      "1",
                      "--wait-s",
                      "60"});
  const auto listening = referee.WaitForLine("\"event\":\"listening\"", 30s);
  ASSERT_TRUE(listening);
  BoxClient bridge(json::parse(*listening).at("port").get<int>());
  ASSERT_TRUE(bridge.connected());
  bridge.Send(R"({"type":"worldstate","teamName":"cyan","intention":"","robots":[],"balls":[],)"
              R"("obstacles":[],"ageMs":0})");
  bridge.Send("not a worldstate");
  const std::vector<wisdom::RefereeCommand> got = bridge.ReadUntilEndGame(120s);
  ASSERT_GE(got.size(), 7u);

  std::vector<K> kinds;
  for (const auto& c : got) kinds.push_back(c.command);
  EXPECT_EQ(std::vector<K>(kinds.begin(), kinds.begin() + 5),
            (std::vector<K>{K::kWelcome, K::kFirstHalf, K::kStop, K::kKickoff, K::kStart}));
  EXPECT_EQ(got[3].target_team, "cyan");
  EXPECT_EQ(std::vector<K>(kinds.end() - 2, kinds.end()), (std::vector<K>{K::kStop, K::kEndGame}));
  // Nobody plays: the kick-off's timer runs out, the ball is stuck, dropped.
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), K::kDropBall), kinds.end());
  const auto half_time = std::find(kinds.begin(), kinds.end(), K::kHalfTime);
  ASSERT_NE(half_time, kinds.end());
  const auto second = std::find(half_time, kinds.end(), K::kSecondHalf);
  ASSERT_NE(second, kinds.end());
  const auto kickoff2 = std::find(second, kinds.end(), K::kKickoff);
  ASSERT_NE(kickoff2, kinds.end());
  EXPECT_EQ(got[static_cast<std::size_t>(kickoff2 - kinds.begin())].target_team, "magenta");

  // The first STOP had the ball put on the centre spot: the world did it.
  const auto now = truth->TakeLatest();
  ASSERT_TRUE(now);
  EXPECT_LT(std::hypot(now->ball.position[0], now->ball.position[1]), 0.05);

  const auto summary = referee.WaitForLine("\"event\":\"summary\"", 30s);
  ASSERT_TRUE(summary);
  ASSERT_EQ(referee.Wait(30s), 0);
  const json s = json::parse(*summary);
  EXPECT_TRUE(s.at("finished").get<bool>());
  EXPECT_GE(s.at("stuck").get<int>(), 1);
  EXPECT_GE(s.at("timer_expired").get<int>(), 2);  // both kick-offs
  EXPECT_GE(s.at("placements").get<int>(), 3);
  ASSERT_EQ(s.at("clients").size(), 1u);
  EXPECT_EQ(s["clients"][0].at("team"), "cyan");
  EXPECT_EQ(s["clients"][0].at("worldstates"), 1);
  EXPECT_EQ(s["clients"][0].at("bad_frames"), 1);
  w.world.Terminate();
}

TEST(RefereeProcessTest, PlaysAScriptOverTcpAndPlacesItsBalls) {
  const std::string d = std::to_string(testing::domains::kRefereeProcess + 1);
  const std::string script = std::string(PETREL_BINARY_DIR) + "/referee_process_test_game.txt";
  {
    std::ofstream out(script);
    out << "0 STOP ball=-4,2\n0.5 FREEKICK cyan\n1 START\n1.5 STOP\n2 END_GAME\n";
  }
  EmptyWorld w(testing::domains::kRefereeProcess + 1, {"--rtf", "2"});
  auto& truth = w.truth;
  ASSERT_TRUE(truth->WaitForData(30000ms)) << "simworld publishes no ground truth";
  Subprocess referee({BinPath("petrel-referee"), "--domain", d, "--transport", "shm", "--listen",
                      "0", "--bind", "127.0.0.1", "--script", script});
  const auto listening = referee.WaitForLine("\"event\":\"listening\"", 30s);
  ASSERT_TRUE(listening);
  BoxClient bridge(json::parse(*listening).at("port").get<int>());
  ASSERT_TRUE(bridge.connected());
  const std::vector<wisdom::RefereeCommand> got = bridge.ReadUntilEndGame(60s);
  std::vector<K> kinds;
  for (const auto& c : got) kinds.push_back(c.command);
  EXPECT_EQ(kinds, (std::vector<K>{K::kStop, K::kFreeKick, K::kStart, K::kStop, K::kEndGame}));
  ASSERT_EQ(got.size(), 5u);
  EXPECT_EQ(got[1].target_team, "cyan");
  const auto now = truth->TakeLatest();
  ASSERT_TRUE(now);
  EXPECT_NEAR(now->ball.position[0], -4.0, 0.05);
  EXPECT_NEAR(now->ball.position[1], 2.0, 0.05);
  const auto summary = referee.WaitForLine("\"event\":\"summary\"", 30s);
  ASSERT_TRUE(summary);
  EXPECT_EQ(referee.Wait(30s), 0);
  EXPECT_EQ(json::parse(*summary).at("placements"), 1);
  w.world.Terminate();
}

TEST(RefereeProcessTest, BadOptionsSayWhatWasExpected) {
  Subprocess one_team({BinPath("petrel-referee"), "--teams", "cyan"});
  EXPECT_NE(one_team.Wait(10s), 0);
  // stderr into the pipe: the sentence is the point.
  Subprocess kickoff({"/bin/sh", "-c",
                      BinPath("petrel-referee") + " --first-kickoff blue --domain " +
                          std::to_string(testing::domains::kRefereeProcess) + " 2>&1"});
  EXPECT_EQ(kickoff.Wait(10s), 2);
  const auto& lines = kickoff.lines();
  const bool said = std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
    return l.find("--first-kickoff blue: expected cyan or magenta") != std::string::npos;
  });
  EXPECT_TRUE(said);
}

}  // namespace
}  // namespace petrel
