// A raw writer (the generated types' CDR through a WirePublisher, past every
// check of Petrel's Writer) sends a TeamBus bad samples: the bus drops and
// counts each, says each writer's kind of flaw once, naming the writer, and goes
// on delivering good samples, from the same writer too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <mutex>
#include <thread>

#include "petrel/comms/recording.h"
#include "petrel/comms/team_bus.h"
#include "petrel/testing/domains.h"
#include "petrel/testing/sample_messages.h"
#include "wire_bytes.h"

namespace petrel::comms {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

class Lines {
 public:
  void Add(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.push_back(line);
  }
  std::vector<std::string> Get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return lines_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> lines_;
};

template <typename Plain>
typename internal::WireType<Plain>::Type Wire(const Plain& plain) {
  typename internal::WireType<Plain>::Type wire;
  internal::ToIdl(plain, &wire);
  return wire;
}

// Polls @p done until it holds or 10 s pass (real time: discovery and delivery).
template <typename F>
bool Eventually(F done) {
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

TEST(RejectedSamplesTest, TeamBusDropsCountsAndSaysBadSamplesOnceAndGoesOn) {
  const int domain = petrel::testing::domains::kRejectedSamples;
  wisdom::ManualClock clock(wisdom::Seconds(100));
  Lines lines;
  ParticipantConfig config;
  config.domain_id = domain;
  config.team = "cyan";
  config.robot = 1;
  config.team_size = 3;
  config.max_stamp_lead = wisdom::Seconds(10);
  config.clock = &clock;
  config.log = [&](const std::string& line) { lines.Add(line); };
  TeamBus dut(config);

  ParticipantConfig raw_config = config;
  raw_config.name = "raw-writer";
  raw_config.log = nullptr;
  auto raw = WirePublisher::Create(raw_config);
  const std::string team_partition = PartitionFor(TopicScope::kTeam, "cyan", 0);
  const int world = raw->AddWriter(GetTopicInfo(TopicId::kWorldInfo).name,
                                   SchemaOf(TopicId::kWorldInfo).type_name, team_partition);
  const int commitments = raw->AddWriter(GetTopicInfo(TopicId::kCommitment).name,
                                         SchemaOf(TopicId::kCommitment).type_name, team_partition);
  const int referee = raw->AddWriter(GetTopicInfo(TopicId::kRefereeCommand).name,
                                     SchemaOf(TopicId::kRefereeCommand).type_name,
                                     PartitionFor(TopicScope::kReferee, "cyan", 0));
  ASSERT_TRUE(Eventually([&] {
    return raw->matched_readers(world) >= 1 && raw->matched_readers(commitments) >= 1 &&
           raw->matched_readers(referee) >= 1;
  }));

  // WorldInfo is best effort: each sample is sent until it arrived, so what
  // arrived is known exactly.
  auto send = [&](auto& reader, int writer, const std::vector<std::uint8_t>& cdr) {
    const std::uint64_t before = reader.stats().received;
    for (int attempt = 0; attempt < 20; ++attempt) {
      // The source timestamp is the system clock's, as Fast DDS stamps: the
      // commitment topic's lifespan counts from it.
      const auto now = std::chrono::system_clock::now().time_since_epoch();
      raw->Write(writer, cdr.data(), cdr.size(),
                 std::chrono::duration_cast<std::chrono::nanoseconds>(now).count());
      if (reader.WaitForReceived(before + 1, 500ms)) return;
    }
    FAIL() << "a sample never arrived";
  };
  auto& world_in = dut.world_info_reader();
  auto& commitment_in = dut.commitment_reader();
  auto& referee_in = dut.referee_reader();

  wisdom::WorldInfo good = petrel::testing::SampleWorldInfo("cyan", 0);
  good.stamp = wisdom::Seconds(100);
  // A robot beyond the team of 3, five times: said once, counted five times.
  idl::WorldInfo w = Wire(good);
  w.robot(7);
  for (int i = 0; i < 5; ++i) send(world_in, world, testing::CdrOf<wisdom::WorldInfo>(w));
  w = Wire(good);
  w.pose().x(std::numeric_limits<double>::quiet_NaN());
  send(world_in, world, testing::CdrOf<wisdom::WorldInfo>(w));
  w = Wire(good);
  w.stamp_ns(wisdom::Seconds(111).count());  // 11 s ahead of the receiver
  send(world_in, world, testing::CdrOf<wisdom::WorldInfo>(w));
  w = Wire(good);
  w.obstacles().resize(wisdom::kMaxObstacles + 1);
  send(world_in, world, testing::CdrOf<wisdom::WorldInfo>(w));
  good.team = std::string(31, 'c');  // another team's, to lengthen its name
  send(world_in, world,
       testing::LengthenFirstString(testing::CdrOf<wisdom::WorldInfo>(Wire(good))));
  good.team = "cyan";
  // The same writer's good sample goes through.
  send(world_in, world, testing::CdrOf<wisdom::WorldInfo>(Wire(good)));

  idl::CommitmentMessage m = Wire(petrel::testing::Sample<wisdom::CommitmentMessage>());
  m.team("cyan");
  m.sender(2);
  m.addressee(1);
  m.requester(2);
  m.stamp_ns(wisdom::Seconds(100).count());
  idl::CommitmentMessage bad = m;
  bad.kind(static_cast<idl::CommitmentKind>(9));
  for (int i = 0; i < 3; ++i)
    send(commitment_in, commitments, testing::CdrOf<wisdom::CommitmentMessage>(bad));
  bad = m;
  bad.addressee(5);
  send(commitment_in, commitments, testing::CdrOf<wisdom::CommitmentMessage>(bad));
  send(commitment_in, commitments, testing::CdrOf<wisdom::CommitmentMessage>(m));

  idl::RefereeCommand r = Wire(petrel::testing::Sample<wisdom::RefereeCommand>());
  r.stamp_ns(wisdom::Seconds(100).count());
  idl::RefereeCommand bad_r = r;
  bad_r.command(static_cast<idl::RefereeCommandKind>(40));
  send(referee_in, referee, testing::CdrOf<wisdom::RefereeCommand>(bad_r));
  send(referee_in, referee, testing::CdrOf<wisdom::RefereeCommand>(r));
  // The referee's bridge stamps with its own steady clock, not the team's:
  // a command stamped far ahead of the robot's clock is taken.
  idl::RefereeCommand later = r;
  later.stamp_ns(wisdom::Seconds(39044).count());
  later.sequence_number(r.sequence_number() + 1);
  send(referee_in, referee, testing::CdrOf<wisdom::RefereeCommand>(later));

  EXPECT_EQ(world_in.rejected(), 9u);
  EXPECT_EQ(commitment_in.rejected(), 4u);
  EXPECT_EQ(referee_in.rejected(), 1u);
  EXPECT_EQ(world_in.stats().rejected, 9u);

  // The bus goes on: the good samples are there, and only they.
  std::vector<wisdom::WorldInfo> infos;
  dut.TakeWorldInfo(&infos);
  ASSERT_EQ(infos.size(), 1u);
  EXPECT_EQ(infos[0].robot, 0);
  EXPECT_EQ(infos[0].team, "cyan");
  std::vector<wisdom::CommitmentMessage> messages;
  dut.TakeCommitments(&messages);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0].sender, 2);
  std::vector<wisdom::RefereeCommand> commands;
  dut.TakeRefereeCommands(&commands);
  ASSERT_FALSE(commands.empty());
  EXPECT_EQ(commands.back().stamp, wisdom::Seconds(39044));  // the bridge's clock: taken

  // One line per writer and kind of flaw, naming the writer and the flaw.
  const std::vector<std::string> said = lines.Get();
  ASSERT_EQ(said.size(), 8u) << ::testing::PrintToString(said);
  for (const std::string& line : said)
    EXPECT_THAT(line, HasSubstr("dropped a sample from writer "));
  EXPECT_THAT(said[0], HasSubstr("petrel/WorldInfo: dropped a sample from writer "));
  EXPECT_THAT(said[0], HasSubstr("WorldInfo.robot is 7, expected a robot of team cyan, 0..2"));
  EXPECT_THAT(said[1], HasSubstr("WorldInfo.pose is nan, expected a finite number"));
  EXPECT_THAT(said[2], HasSubstr("WorldInfo.stamp_ns is 111000000000, expected at most "
                                 "110000000000"));
  EXPECT_THAT(said[3], HasSubstr("WorldInfo.obstacles is 33 elements, expected at most 32"));
  EXPECT_THAT(said[4], HasSubstr("petrel::idl::WorldInfo's strings is 8 bytes more"));
  EXPECT_THAT(said[5], HasSubstr("CommitmentMessage.kind is 9, expected 0..5"));
  EXPECT_THAT(said[6], HasSubstr("CommitmentMessage.addressee is 5"));
  EXPECT_THAT(said[7], HasSubstr("RefereeCommand.command is 40, expected 0..30"));
  // The lines name the raw writer: its GUID, the same on each of its topics'
  // lines up to the entity id.
  const std::string guid_prefix = said[0].substr(said[0].find("writer ") + 7, 20);
  EXPECT_THAT(said[5], HasSubstr(guid_prefix));
}

}  // namespace
}  // namespace petrel::comms
