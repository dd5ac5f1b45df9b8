// Tests for comms/src/participant.cpp, comms/src/endpoints.cpp and
// comms/src/team_bus.cpp within one process (real Fast DDS on loopback).
#include "petrel/comms/participant.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/comms/team_bus.h"
#include "petrel/testing/domains.h"
#include "petrel/testing/sample_messages.h"

namespace petrel::comms {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;
namespace domains = petrel::testing::domains;

ParticipantConfig Config(int domain, const std::string& team, int robot) {
  ParticipantConfig c;
  c.domain_id = domain;
  c.team = team;
  c.robot = robot;
  return c;
}

TEST(ParticipantTest, RejectsBadConfig) {
  EXPECT_THAT([] { Participant::Create(Config(233, "cyan", 1)); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("0..232")));
  EXPECT_THAT([] { Participant::Create(Config(1, "", 1)); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("team name")));
  EXPECT_THAT([] { Participant::Create(Config(1, "cyan", 300)); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("0..255")));
  ParticipantConfig server = Config(1, "cyan", 1);
  server.discovery = Discovery::kServer;
  server.discovery_servers = "127.0.0.1:notaport";
  EXPECT_THAT([&] { Participant::Create(server); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("port must be a number")));
}

// A Discovery Server is named by IPv4 address or host name (a robot laptop on
// the team's Wi-Fi); a name that does not resolve is said so.
TEST(ParticipantTest, DiscoveryServersMayBeHostNames) {
  ParticipantConfig c = Config(domains::kDiscoveryNames, "cyan", 1);
  c.discovery = Discovery::kServer;
  c.discovery_servers = "localhost:11871";
  EXPECT_NO_THROW(Participant::Create(c));
  c.discovery_servers = "no-such-host.invalid:11871";
  EXPECT_THAT([&] { Participant::Create(c); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr(
                  "discovery server host 'no-such-host.invalid' is not an IPv4 address and "
                  "does not resolve")));
}

TEST(ParticipantTest, ValuesThatDoNotFitTheWireAreErrorsNotTruncations) {
  auto dut = Participant::Create(Config(domains::kWireBounds, "cyan", 1));
  auto world = dut->CreateWriter<wisdom::WorldInfo>();
  wisdom::WorldInfo info = petrel::testing::SampleWorldInfo("cyan", 1);
  info.team = std::string(40, 'x');
  EXPECT_THAT([&] { world->Write(info); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("at most 31 fit")));
  info.team = "cyan";
  info.obstacles.resize(wisdom::kMaxObstacles + 1);
  EXPECT_THAT([&] { world->Write(info); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("WorldInfo.obstacles has 33")));
  auto camera = dut->CreateWriter<wisdom::CameraFrame>();
  wisdom::CameraFrame frame = petrel::testing::Sample<wisdom::CameraFrame>();
  frame.data.pop_back();
  EXPECT_THAT([&] { camera->Write(frame); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("bytes; a 640x480 rgb8 frame has")));
  auto kicker = dut->CreateWriter<wisdom::KickerCommand>();
  wisdom::KickerCommand kick;
  kick.strength = 1.5;
  EXPECT_THAT([&] { kicker->Write(kick); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("outside [0, 1]")));
}

TEST(ParticipantTest, InjectedDelayHoldsSamplesOnTheParticipantClock) {
  wisdom::ManualClock clock(wisdom::Seconds(10));
  ParticipantConfig config = Config(domains::kDelayHook, "cyan", 2);
  config.clock = &clock;
  config.faults.AddFromString("commitment=0@50");
  auto receiver = Participant::Create(config);
  auto sender = Participant::Create(Config(domains::kDelayHook, "cyan", 1));
  auto reader = receiver->CreateReader<wisdom::CommitmentMessage>();
  auto writer = sender->CreateWriter<wisdom::CommitmentMessage>();
  ASSERT_TRUE(writer->WaitForReaders(1, 20s));
  writer->Write(petrel::testing::Sample<wisdom::CommitmentMessage>());
  ASSERT_TRUE(reader->WaitForReceived(1, 20s));
  std::vector<wisdom::CommitmentMessage> got;
  EXPECT_EQ(reader->Take(&got), 0u);  // received, not due: the clock has not moved
  clock.Advance(std::chrono::milliseconds(49));
  EXPECT_EQ(reader->Take(&got), 0u);
  clock.Advance(std::chrono::milliseconds(1));
  EXPECT_TRUE(reader->WaitForData(1s));
  EXPECT_EQ(reader->Take(&got), 1u);
  EXPECT_EQ(got.at(0), petrel::testing::Sample<wisdom::CommitmentMessage>());
  EXPECT_THAT([&] { reader->SetListener([](const wisdom::CommitmentMessage&) {}); },
              ::testing::ThrowsMessage<std::logic_error>(HasSubstr("injected delay")));
}

TEST(ParticipantTest, EndpointsOutliveTheirParticipantObject) {
  auto dut = Participant::Create(Config(domains::kEndpointLifetime, "cyan", 1));
  auto writer = dut->CreateWriter<wisdom::CommitmentMessage>();
  auto reader = dut->CreateReader<wisdom::CommitmentMessage>();
  dut.reset();  // the DDS participant lives on while its endpoints do
  ASSERT_TRUE(writer->WaitForReaders(1, 20s));
  writer->Write(petrel::testing::Sample<wisdom::CommitmentMessage>());
  ASSERT_TRUE(reader->WaitForData(20s));
  EXPECT_EQ(reader->TakeLatest(), petrel::testing::Sample<wisdom::CommitmentMessage>());
}

TEST(TeamBusTest, StampsOutgoingAndHidesTheRobotsOwnEcho) {
  wisdom::ManualClock clock(wisdom::Seconds(5));
  ParticipantConfig c1 = Config(domains::kTeamBus, "cyan", 1);
  c1.clock = &clock;
  TeamBus robot1(c1);
  TeamBus robot2(Config(domains::kTeamBus, "cyan", 2));
  TeamBus robot3(Config(domains::kTeamBus, "cyan", 3));
  // Matching is complete only when both sides know each other: a best-effort
  // sample sent before the reader knows the writer is discarded.
  ASSERT_TRUE(robot1.world_info_writer().WaitForReaders(3, 20s));  // its own reader, too
  ASSERT_TRUE(robot1.commitment_writer().WaitForReaders(3, 20s));
  for (TeamBus* bus : {&robot1, &robot2, &robot3}) {
    ASSERT_TRUE(bus->world_info_reader().WaitForWriters(3, 20s));
    ASSERT_TRUE(bus->commitment_reader().WaitForWriters(3, 20s));
  }

  wisdom::WorldInfo info;
  info.pose = {1.0, 2.0, 0.5};
  info.team = "someone-else";  // overwritten: the bus knows who it is
  robot1.Publish(info);
  wisdom::CommitmentMessage to3;
  to3.kind = wisdom::CommitmentKind::kConfirm;
  to3.addressee = 3;
  robot1.Publish(to3);

  ASSERT_TRUE(robot2.world_info_reader().WaitForData(20s));
  std::vector<wisdom::WorldInfo> infos;
  ASSERT_EQ(robot2.TakeWorldInfo(&infos), 1u);
  EXPECT_EQ(infos[0].team, "cyan");
  EXPECT_EQ(infos[0].robot, 1);
  EXPECT_EQ(infos[0].sequence, 1u);
  EXPECT_EQ(infos[0].stamp, wisdom::Seconds(5));
  EXPECT_EQ(infos[0].pose, info.pose);

  ASSERT_TRUE(robot3.commitment_reader().WaitForData(20s));
  std::vector<wisdom::CommitmentMessage> messages;
  ASSERT_EQ(robot3.TakeCommitments(&messages), 1u);
  EXPECT_EQ(messages[0].sender, 1);
  EXPECT_EQ(messages[0].kind, wisdom::CommitmentKind::kConfirm);

  // Robot 2 got the message too (reliable), but it is addressed to 3.
  ASSERT_TRUE(robot2.commitment_reader().WaitForReceived(1, 20s));
  ASSERT_TRUE(robot2.commitment_reader().WaitForData(1s));
  messages.clear();
  EXPECT_EQ(robot2.TakeCommitments(&messages), 0u);
  // Robot 1 hears its own samples on DDS and the bus hides them.
  ASSERT_TRUE(robot1.world_info_reader().WaitForData(20s));
  infos.clear();
  EXPECT_EQ(robot1.TakeWorldInfo(&infos), 0u);
}

// A robot's loop sleeps until its next tick or until a referee command or a
// commitment message arrives; a teammate's WorldInfo does not wake it.
TEST(TeamBusTest, RefereeCommandsAndCommitmentMessagesWakeTheRobot) {
  TeamBus robot1(Config(domains::kWakeup, "cyan", 1));
  TeamBus robot2(Config(domains::kWakeup, "cyan", 2));
  auto referee = Participant::Create(Config(domains::kWakeup, "refbox", 0));
  auto box = referee->CreateWriter<wisdom::RefereeCommand>();
  ASSERT_TRUE(robot1.world_info_writer().WaitForReaders(2, 20s));
  ASSERT_TRUE(robot1.commitment_writer().WaitForReaders(2, 20s));
  ASSERT_TRUE(box->WaitForReaders(2, 20s));
  ASSERT_TRUE(robot2.world_info_reader().WaitForWriters(2, 20s));
  ASSERT_TRUE(robot2.commitment_reader().WaitForWriters(2, 20s));
  ASSERT_TRUE(robot2.referee_reader().WaitForWriters(1, 20s));
  Wakeup wakeup;
  robot2.SetWakeup(&wakeup);
  EXPECT_FALSE(robot2.HasUrgent());

  robot1.Publish(petrel::testing::SampleWorldInfo("cyan", 1));
  ASSERT_TRUE(robot2.world_info_reader().WaitForData(20s));
  EXPECT_FALSE(wakeup.WaitUntil(std::chrono::steady_clock::now() + 200ms));
  EXPECT_FALSE(robot2.HasUrgent());

  wisdom::CommitmentMessage request;
  request.kind = wisdom::CommitmentKind::kRequest;
  robot1.Publish(request);
  EXPECT_TRUE(wakeup.WaitUntil(std::chrono::steady_clock::now() + 20s));
  EXPECT_TRUE(robot2.HasUrgent());
  std::vector<wisdom::CommitmentMessage> messages;
  EXPECT_EQ(robot2.TakeCommitments(&messages), 1u);
  EXPECT_FALSE(robot2.HasUrgent());

  wisdom::RefereeCommand stop;
  stop.command = wisdom::RefereeCommandKind::kStop;
  box->Write(stop);
  EXPECT_TRUE(wakeup.WaitUntil(std::chrono::steady_clock::now() + 20s));
  EXPECT_TRUE(robot2.HasUrgent());
  std::vector<wisdom::RefereeCommand> commands;
  EXPECT_EQ(robot2.TakeRefereeCommands(&commands), 1u);
  EXPECT_FALSE(robot2.HasUrgent());
  robot2.SetWakeup(nullptr);
}

}  // namespace
}  // namespace petrel::comms
