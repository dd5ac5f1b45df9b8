// Tests for services/refbox: the script parser, the RefBox protocol, and the
// petrel-refbox process playing a script and relaying a (test-made) referee box
// over real TCP on loopback.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/comms/participant.h"
#include "petrel/testing/domains.h"
#include "petrel/testing/subprocess.h"
#include "referee_script.h"

namespace petrel::services {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;
namespace domains = petrel::testing::domains;

TEST(RefereeScriptTest, ParsesCommandsTeamsAndRobots) {
  const auto dut = ParseRefereeScript(
      "# a game\n0 STOP\n0.5 KICKOFF cyan   # ours\n\n2 START\n3 SUBSTITUTION magenta 4\n", "g");
  ASSERT_EQ(dut.size(), 4u);
  EXPECT_EQ(dut[1].command.command, wisdom::RefereeCommandKind::kKickoff);
  EXPECT_EQ(dut[1].command.target_team, "cyan");
  EXPECT_DOUBLE_EQ(dut[1].at_s, 0.5);
  EXPECT_EQ(dut[1].line, 3);
  EXPECT_EQ(dut[3].command.robot, 4);
}

TEST(RefereeScriptTest, ErrorsNameFileLineAndWhatWasExpected) {
  EXPECT_THAT([] { ParseRefereeScript("0 STOP\n1 KICK_OFF cyan\n", "game.txt"); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("game.txt:2: error: unknown command 'KICK_OFF'")));
  EXPECT_THAT([] { ParseRefereeScript("2 STOP\n1 START\n", "g"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("g:2: error: time 1")));
  EXPECT_THAT([] { ParseRefereeScript("soon STOP\n", "g"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("not a number")));
  EXPECT_THAT([] { ParseRefereeScript("1 STOP cyan 3 extra\n", "g"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("unexpected 'extra'")));
  EXPECT_THAT([] { LoadRefereeScript("/nonexistent/game.txt"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("cannot read")));
}

comms::ParticipantConfig Config(int domain) {
  comms::ParticipantConfig c;
  c.domain_id = domain;
  c.team = "cyan";
  c.robot = 2;
  return c;
}

std::vector<wisdom::RefereeCommand> Receive(comms::Reader<wisdom::RefereeCommand>* reader,
                                            std::size_t count) {
  std::vector<wisdom::RefereeCommand> got;
  while (got.size() < count && reader->WaitForData(30s)) reader->Take(&got);
  return got;
}

TEST(RefBoxProcessTest, PlaysAScriptInOrder) {
  auto robot = comms::Participant::Create(Config(domains::kRefboxScript));
  auto reader = robot->CreateReader<wisdom::RefereeCommand>();
  // The script waits a second before its commands, so this reader has matched.
  const std::string script = std::string(PETREL_BINARY_DIR) + "/refbox_test_game.txt";
  std::ofstream(script) << "1.0 STOP\n1.1 THROWIN magenta\n1.2 START\n1.3 STOP\n"
                           "1.4 PENALTY cyan\n1.5 START\n";
  testing::Subprocess refbox({testing::BinPath("petrel-refbox"), "--domain",
                              std::to_string(domains::kRefboxScript), "--script", script,
                              "--exit-when-done"});
  const auto got = Receive(reader.get(), 6);
  ASSERT_EQ(got.size(), 6u);
  const std::vector<wisdom::RefereeCommandKind> expected = {
      wisdom::RefereeCommandKind::kStop,    wisdom::RefereeCommandKind::kThrowIn,
      wisdom::RefereeCommandKind::kStart,   wisdom::RefereeCommandKind::kStop,
      wisdom::RefereeCommandKind::kPenalty, wisdom::RefereeCommandKind::kStart};
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].command, expected[i]) << i;
    EXPECT_EQ(got[i].sequence, i + 1);
  }
  EXPECT_EQ(got[1].target_team, "magenta");
  EXPECT_EQ(refbox.Wait(30s), 0);
}

TEST(RefBoxProcessTest, RelaysARefereeBoxOverTcp) {
  // A referee box of our own: a TCP server on an ephemeral loopback port.
  const int server = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(server, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(listen(server, 1), 0);
  socklen_t length = sizeof address;
  getsockname(server, reinterpret_cast<sockaddr*>(&address), &length);
  const std::string port = std::to_string(ntohs(address.sin_port));

  auto robot = comms::Participant::Create(Config(domains::kRefboxBridge));
  auto reader = robot->CreateReader<wisdom::RefereeCommand>();
  testing::Subprocess bridge({testing::BinPath("petrel-refbox"), "--domain",
                              std::to_string(domains::kRefboxBridge), "--bridge",
                              "127.0.0.1:" + port, "--team-address", "cyan=224.16.32.201"});
  const int connection = accept(server, nullptr, nullptr);
  ASSERT_GE(connection, 0);
  ASSERT_TRUE(bridge.WaitForLine("connected", 30s));
  ASSERT_TRUE(reader->WaitForWriters(1, 30s));
  // Matching is done once the first command came through: before that, the
  // box's writer may not know this reader yet, and a transient-local late
  // joiner gets only the newest command.
  const std::string stop = std::string(R"({"command":"STOP","targetTeam":"","robotID":0})") + '\0';
  std::vector<wisdom::RefereeCommand> got;
  while (got.empty()) {
    ASSERT_EQ(write(connection, stop.data(), stop.size()), static_cast<ssize_t>(stop.size()));
    if (reader->WaitForData(1s)) reader->Take(&got);
  }
  EXPECT_EQ(got.back().command, wisdom::RefereeCommandKind::kStop);
  const std::string frames = std::string(R"({"command":"CORNER","targetTeam":"224.16.32.201",)") +
                             R"("robotID":0})" + '\0' + R"({"command":"garbage)" + '\0' +
                             R"({"command":"START","targetTeam":"","robotID":0})" + '\0';
  ASSERT_EQ(write(connection, frames.data(), frames.size()), static_cast<ssize_t>(frames.size()));
  got = Receive(reader.get(), 2);
  // Extra STOPs of the matching loop may still be on their way: skip them.
  while (!got.empty() && got.front().command == wisdom::RefereeCommandKind::kStop) {
    got.erase(got.begin());
    if (got.size() < 2 && reader->WaitForData(30s)) reader->Take(&got);
  }
  ASSERT_EQ(got.size(), 2u);  // the malformed frame is reported and skipped
  EXPECT_EQ(got[0].command, wisdom::RefereeCommandKind::kCorner);
  EXPECT_EQ(got[0].target_team, "cyan");
  EXPECT_EQ(got[1].command, wisdom::RefereeCommandKind::kStart);
  close(connection);
  close(server);
}

}  // namespace
}  // namespace petrel::services
