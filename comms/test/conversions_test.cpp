// Tests for comms/src/conversions.cpp: every type's round trip (plain -> IDL ->
// plain, and through CDR bytes), the wire bounds of strings and sequences, every
// enum value and one past, robot numbers, stamps and non-finite numbers.
#include "conversions.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "petrel/comms/errors.h"
#include "petrel/comms/recording.h"
#include "petrel/testing/sample_messages.h"
#include "wire_bytes.h"

namespace petrel::comms::internal {
namespace {

using petrel::testing::Sample;
using ::testing::HasSubstr;
using Limits = ReceiveLimits;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename Plain>
typename WireType<Plain>::Type Wire(const Plain& plain) {
  typename WireType<Plain>::Type wire;
  ToIdl(plain, &wire);
  return wire;
}

// The flaw FromIdl finds in @p wire, as "field|value|expected"; "" for none.
template <typename Plain>
std::string FlawOf(const typename WireType<Plain>::Type& wire, const Limits& limits = {}) {
  Plain out;
  const std::optional<Flaw> flaw = FromIdl(wire, limits, &out);
  return flaw ? flaw->field + "|" + flaw->value + "|" + flaw->expected : "";
}

template <typename Plain>
class RoundTripTest : public ::testing::Test {};
using AllTypes =
    ::testing::Types<wisdom::WorldInfo, wisdom::CommitmentMessage, wisdom::RefereeCommand,
                     wisdom::WheelVelocityCommand, wisdom::KickerCommand,
                     wisdom::BallHandlerCommand, wisdom::OdometryReading, wisdom::CameraFrame,
                     wisdom::CameraDetections, wisdom::NetStateMessage, SimClockTick, SimTickDone,
                     BallPlacement, GroundTruth>;
TYPED_TEST_SUITE(RoundTripTest, AllTypes);

TYPED_TEST(RoundTripTest, PlainToIdlToPlainAndThroughCdrIsEqual) {
  for (int seed : {1, 2}) {
    const TypeParam in = Sample<TypeParam>(seed);
    const auto wire = Wire(in);
    TypeParam out;
    const std::optional<Flaw> flaw = FromIdl(wire, Limits{}, &out);
    EXPECT_FALSE(flaw) << flaw->field << " " << flaw->value;
    EXPECT_TRUE(out == in) << "seed " << seed;
    // Through the bytes, as a reader gets them: the checked deserialiser finds
    // nothing wrong with a good sample.
    const std::vector<std::uint8_t> cdr = testing::CdrOf<TypeParam>(wire);
    EXPECT_TRUE(DecodeCdr<TypeParam>(cdr.data(), cdr.size()) == in) << "seed " << seed;
  }
}

TEST(ConversionsTest, StringsAtTheirBoundTravelAndOverItAreRefused) {
  wisdom::WorldInfo info = Sample<wisdom::WorldInfo>();
  info.team = std::string(31, 't');
  info.role = std::string(31, 'r');
  info.behavior = std::string(63, 'b');
  info.custom_flags.assign(16, std::string(31, 'f'));
  const std::vector<std::uint8_t> cdr = testing::CdrOf<wisdom::WorldInfo>(Wire(info));
  EXPECT_TRUE(DecodeCdr<wisdom::WorldInfo>(cdr.data(), cdr.size()) == info);

  // The writer refuses one character more...
  wisdom::WorldInfo over = info;
  over.team += "t";
  idl::WorldInfo wire;
  EXPECT_THAT([&] { ToIdl(over, &wire); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("at most 31 fit")));
  over = info;
  over.behavior += "b";
  EXPECT_THAT([&] { ToIdl(over, &wire); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("at most 63 fit")));

  // ...and a reader refuses bytes that hold one (the generated code would
  // truncate it silently).
  const std::vector<std::uint8_t> longer = testing::LengthenFirstString(cdr);
  EXPECT_THAT([&] { DecodeCdr<wisdom::WorldInfo>(longer.data(), longer.size()); },
              ::testing::ThrowsMessage<CommsError>(
                  HasSubstr("petrel::idl::WorldInfo's strings is 8 bytes more than its fields "
                            "hold, expected every string within its IDL bound")));
  wisdom::CommitmentMessage m = Sample<wisdom::CommitmentMessage>();
  m.team = std::string(31, 'c');
  const std::vector<std::uint8_t> message =
      testing::LengthenFirstString(testing::CdrOf<wisdom::CommitmentMessage>(Wire(m)));
  EXPECT_THROW(DecodeCdr<wisdom::CommitmentMessage>(message.data(), message.size()), CommsError);
}

TEST(ConversionsTest, BytesThatEndEarlyOrRunOnAreRefused) {
  const std::vector<std::uint8_t> cdr =
      testing::CdrOf<wisdom::WorldInfo>(Wire(Sample<wisdom::WorldInfo>()));
  std::vector<std::uint8_t> bytes(cdr.begin(), cdr.end() - 20);
  EXPECT_THAT([&] { DecodeCdr<wisdom::WorldInfo>(bytes.data(), bytes.size()); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("bytes ending inside the sample")));
  bytes.assign(cdr.begin(), cdr.begin() + 2);
  EXPECT_THROW(DecodeCdr<wisdom::WorldInfo>(bytes.data(), bytes.size()), CommsError);
  bytes = cdr;
  bytes.insert(bytes.end(), 8, 0);
  EXPECT_THAT([&] { DecodeCdr<wisdom::WorldInfo>(bytes.data(), bytes.size()); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("8 bytes more than its fields")));
  // Up to 3 bytes of padding are a writer's right.
  bytes = cdr;
  bytes.insert(bytes.end(), 3, 0);
  EXPECT_NO_THROW(DecodeCdr<wisdom::WorldInfo>(bytes.data(), bytes.size()));
}

// Each sequence at its bound converts; one element more is the flaw.
TEST(ConversionsTest, SequencesAtTheirBoundConvertAndOverItAreRefused) {
  idl::WorldInfo w = Wire(Sample<wisdom::WorldInfo>());
  w.obstacles().resize(32);
  w.custom_flags().resize(16);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "");
  w.obstacles().resize(33);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.obstacles|33 elements|at most 32");
  w.obstacles().resize(32);
  w.custom_flags().resize(17);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.custom_flags|17 elements|at most 16");

  idl::NetState n = Wire(Sample<wisdom::NetStateMessage>());
  n.nets().resize(16);
  n.nets()[3].marked().resize(64);
  n.nets()[3].fired().resize(32);
  EXPECT_EQ(FlawOf<wisdom::NetStateMessage>(n), "");
  n.nets()[3].marked().resize(65);
  EXPECT_EQ(FlawOf<wisdom::NetStateMessage>(n), "NetState.nets[3].marked|65 elements|at most 64");
  n.nets()[3].marked().resize(64);
  n.nets()[3].fired().resize(33);
  EXPECT_EQ(FlawOf<wisdom::NetStateMessage>(n), "NetState.nets[3].fired|33 elements|at most 32");
  n.nets()[3].fired().resize(32);
  n.nets().resize(17);
  EXPECT_EQ(FlawOf<wisdom::NetStateMessage>(n), "NetState.nets|17 elements|at most 16");

  idl::CameraDetections d = Wire(Sample<wisdom::CameraDetections>());
  d.detections().resize(256);
  EXPECT_EQ(FlawOf<wisdom::CameraDetections>(d), "");
  d.detections().resize(257);
  EXPECT_EQ(FlawOf<wisdom::CameraDetections>(d),
            "CameraDetections.detections|257 elements|at most 256");

  idl::GroundTruth g = Wire(Sample<GroundTruth>());
  g.robots().resize(16);
  EXPECT_EQ(FlawOf<GroundTruth>(g), "");
  g.robots().resize(17);
  EXPECT_EQ(FlawOf<GroundTruth>(g), "GroundTruth.robots|17 elements|at most 16");

  // Through the bytes: the generated serialiser sends the 33 obstacles as
  // they are, and the reader's side refuses them.
  w.obstacles().resize(33);
  const std::vector<std::uint8_t> cdr = testing::CdrOf<wisdom::WorldInfo>(w);
  EXPECT_THAT([&] { DecodeCdr<wisdom::WorldInfo>(cdr.data(), cdr.size()); },
              ::testing::ThrowsMessage<CommsError>(
                  HasSubstr("WorldInfo.obstacles is 33 elements, expected at most 32")));
}

// The names of a sequence (NetState's fired transitions, WorldInfo's custom
// flags) travel as unbounded strings; their bound and "no NUL inside" are
// checked on receipt.
TEST(ConversionsTest, NamesInSequencesOverTheirBoundOrWithANulAreRefused) {
  idl::NetState n = Wire(Sample<wisdom::NetStateMessage>());
  ASSERT_FALSE(n.nets().empty());
  n.nets()[0].fired() = {"ok", std::string(95, 'f')};
  EXPECT_EQ(FlawOf<wisdom::NetStateMessage>(n), "");
  n.nets()[0].fired()[1] += "f";
  EXPECT_EQ(FlawOf<wisdom::NetStateMessage>(n),
            "NetState.nets[0].fired[1]|96 characters|at most 95 characters, no NUL");
  n.nets()[0].fired()[1] = std::string("a\0b", 3);
  EXPECT_EQ(
      FlawOf<wisdom::NetStateMessage>(n),
      "NetState.nets[0].fired[1]|3 characters with a NUL inside|at most 95 characters, no NUL");

  idl::WorldInfo w = Wire(Sample<wisdom::WorldInfo>());
  w.custom_flags() = {std::string(31, 'c')};
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "");
  w.custom_flags()[0] += "c";
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w),
            "WorldInfo.custom_flags[0]|32 characters|at most 31 characters, no NUL");

  wisdom::NetStateMessage plain = Sample<wisdom::NetStateMessage>();
  plain.nets[0].fired = {std::string(96, 'f')};
  idl::NetState wire;
  EXPECT_THAT([&] { ToIdl(plain, &wire); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("at most 95 fit")));
}

// Found by tests/fuzz (fuzz_cdr, tests/fuzz/seeds/fuzz_cdr/netstate-fired-oom):
// a NetState of 143 bytes declaring 3.5 billion fired transitions made the
// code fastddsgen writes for a sequence of *bounded* strings size the vector
// (113 GB) before it read an element. For the unbounded form Fast CDR checks
// a declared length against the bytes left first: the sample ends early.
TEST(ConversionsTest, ASequenceLongerThanItsBytesIsRefusedBeforeAnythingIsAllocated) {
  // The 4 bytes of a sequence's length just before its first string's length.
  const auto declare_length = [](std::vector<std::uint8_t> cdr, const std::string& first) {
    const auto at = std::search(cdr.begin(), cdr.end(), first.begin(), first.end());
    EXPECT_NE(at, cdr.end());
    const std::uint32_t huge = 0xD3800000u;
    std::memcpy(&*(at - 8), &huge, 4);
    return cdr;
  };
  wisdom::NetStateMessage m = Sample<wisdom::NetStateMessage>();
  m.nets[0].fired = {"FiredMarker"};
  const std::vector<std::uint8_t> net_state =
      declare_length(testing::CdrOf<wisdom::NetStateMessage>(Wire(m)), "FiredMarker");
  EXPECT_THAT([&] { DecodeCdr<wisdom::NetStateMessage>(net_state.data(), net_state.size()); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("bytes ending inside the sample")));

  wisdom::WorldInfo info = Sample<wisdom::WorldInfo>();
  info.custom_flags = {"FlagMarker"};
  const std::vector<std::uint8_t> world_info =
      declare_length(testing::CdrOf<wisdom::WorldInfo>(Wire(info)), "FlagMarker");
  EXPECT_THAT([&] { DecodeCdr<wisdom::WorldInfo>(world_info.data(), world_info.size()); },
              ::testing::ThrowsMessage<CommsError>(HasSubstr("bytes ending inside the sample")));
}

// Every valid value of every enum converts to the same plain value; one past
// the last is the flaw.
TEST(ConversionsTest, EnumsAtEveryValueConvertAndOnePastIsRefused) {
  idl::CommitmentMessage m = Wire(Sample<wisdom::CommitmentMessage>());
  for (int k = 0; k <= 5; ++k) {
    m.kind(static_cast<idl::CommitmentKind>(k));
    wisdom::CommitmentMessage out;
    EXPECT_FALSE(FromIdl(m, Limits{}, &out));
    EXPECT_EQ(static_cast<int>(out.kind), k);
  }
  m.kind(static_cast<idl::CommitmentKind>(6));
  EXPECT_EQ(FlawOf<wisdom::CommitmentMessage>(m), "CommitmentMessage.kind|6|0..5");
  m.kind(idl::COMMITMENT_ACCEPT);
  for (int b = 0; b <= 3; ++b) {
    m.relational_behavior(static_cast<idl::RelationalBehavior>(b));
    wisdom::CommitmentMessage out;
    EXPECT_FALSE(FromIdl(m, Limits{}, &out));
    EXPECT_EQ(static_cast<int>(out.behavior), b);
  }
  m.relational_behavior(static_cast<idl::RelationalBehavior>(4));
  EXPECT_EQ(FlawOf<wisdom::CommitmentMessage>(m), "CommitmentMessage.relational_behavior|4|0..3");

  idl::RefereeCommand r = Wire(Sample<wisdom::RefereeCommand>());
  for (int c = 0; c < wisdom::kNumRefereeCommands; ++c) {
    r.command(static_cast<idl::RefereeCommandKind>(c));
    wisdom::RefereeCommand out;
    EXPECT_FALSE(FromIdl(r, Limits{}, &out));
    EXPECT_EQ(static_cast<int>(out.command), c);
  }
  r.command(static_cast<idl::RefereeCommandKind>(wisdom::kNumRefereeCommands));
  EXPECT_EQ(FlawOf<wisdom::RefereeCommand>(r), "RefereeCommand.command|31|0..30");

  idl::CameraDetections d = Wire(Sample<wisdom::CameraDetections>());
  ASSERT_GE(d.detections().size(), 2u);
  for (int k = 0; k <= 3; ++k) {
    d.detections()[1].kind(static_cast<idl::DetectionKind>(k));
    wisdom::CameraDetections out;
    EXPECT_FALSE(FromIdl(d, Limits{}, &out));
    EXPECT_EQ(static_cast<int>(out.detections[1].kind), k);
  }
  d.detections()[1].kind(static_cast<idl::DetectionKind>(4));
  EXPECT_EQ(FlawOf<wisdom::CameraDetections>(d), "CameraDetections.detections[1].kind|4|0..3");
}

// A pass outlook is checked only when valid: its choice a dynamic pass, its
// policy known, its odds probabilities or -1, its squares 0..5.
TEST(ConversionsTest, APassOutlookOutOfRangeIsRefused) {
  const idl::WorldInfo good = Wire(Sample<wisdom::WorldInfo>(1));
  ASSERT_TRUE(good.pass_outlook().valid());
  idl::WorldInfo w = good;
  w.pass_outlook().choice(0);  // the static pass is no dynamic pass
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w),
            "WorldInfo.pass_outlook.choice|0|1 (short pass) or 2 (long pass)");
  w = good;
  w.pass_outlook().policy(3);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.pass_outlook.policy|3|in [0, 2]");
  w = good;
  w.pass_outlook().p_long(1.5);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.pass_outlook.p_long|1.5|in [0, 1]");
  w.pass_outlook().p_long(kNaN);
  EXPECT_THAT(FlawOf<wisdom::WorldInfo>(w), HasSubstr("WorldInfo.pass_outlook.p_long|"));
  w.pass_outlook().p_long(-1.0);  // not read: fine
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "");
  w.pass_outlook().taker_cell(-1);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.pass_outlook.taker_cell|-1|0..5");
  w = good;
  w.pass_outlook().receiver_cell(6);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.pass_outlook.receiver_cell|6|-1..5");
  w = good;
  w.pass_outlook().receiver(300);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.pass_outlook.receiver|300|-1..255");
  // Not valid: nothing in it is read, and it arrives as no outlook.
  w.pass_outlook().valid(false);
  wisdom::WorldInfo out;
  EXPECT_FALSE(FromIdl(w, Limits{}, &out));
  EXPECT_EQ(out.pass_outlook, wisdom::PassOutlook{});
}

TEST(ConversionsTest, NonFiniteNumbersAreRefused) {
  const idl::WorldInfo good = Wire(Sample<wisdom::WorldInfo>());
  idl::WorldInfo w = good;
  w.pose().x(kNaN);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.pose|nan|a finite number");
  w = good;
  w.velocity().y(-kInf);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.velocity|-inf|a finite number");
  w = good;
  w.pose_covariance()[4] = kInf;
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.pose_covariance|inf|a finite number");
  w = good;
  w.ball().position().x(kNaN);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.ball.position|nan|a finite number");
  w = good;
  w.obstacles().resize(3);
  w.obstacles()[2].radius(kNaN);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.obstacles[2].radius|nan|a finite number");

  idl::KickerCommand k = Wire(Sample<wisdom::KickerCommand>());
  k.strength(kNaN);
  EXPECT_EQ(FlawOf<wisdom::KickerCommand>(k), "KickerCommand.strength|nan|in [0, 1]");
  k.strength(1.5);
  EXPECT_EQ(FlawOf<wisdom::KickerCommand>(k), "KickerCommand.strength|1.5|in [0, 1]");
  idl::WheelVelocityCommand v = Wire(Sample<wisdom::WheelVelocityCommand>());
  v.wheel_rad_s()[2] = kNaN;
  EXPECT_EQ(FlawOf<wisdom::WheelVelocityCommand>(v),
            "WheelVelocityCommand.wheel_rad_s|nan|a finite number");
  idl::GroundTruth g = Wire(Sample<GroundTruth>());
  g.robots()[0].pose().theta(kInf);
  EXPECT_EQ(FlawOf<GroundTruth>(g), "GroundTruth.robots[0].pose|inf|a finite number");
  idl::BallPlacement p = Wire(Sample<BallPlacement>());
  p.position().y(kNaN);
  EXPECT_EQ(FlawOf<BallPlacement>(p), "BallPlacement.position|nan|a finite number");
}

// Robot numbers are 0..255, and within the team when the receiver knows its
// size and the sample is of its team.
TEST(ConversionsTest, RobotNumbersOutsideTheTeamAreRefused) {
  idl::WorldInfo w = Wire(Sample<wisdom::WorldInfo>());  // team "ping"
  w.robot(256);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w), "WorldInfo.robot|256|0..255");
  Limits team;
  team.team = "ping";
  team.team_size = 5;
  w.robot(4);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w, team), "");
  w.robot(5);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w, team), "WorldInfo.robot|5|a robot of team ping, 0..4");
  w.team("pong");  // another team's size is not known here
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w, team), "");

  idl::CommitmentMessage m = Wire(Sample<wisdom::CommitmentMessage>());  // team "ping"
  m.addressee(idl::COMMITMENT_BROADCAST);
  EXPECT_EQ(FlawOf<wisdom::CommitmentMessage>(m, team), "");
  m.addressee(7);
  EXPECT_EQ(FlawOf<wisdom::CommitmentMessage>(m, team),
            "CommitmentMessage.addressee|7|a robot of team ping, 0..4 or 65535");
  m.addressee(300);
  EXPECT_EQ(FlawOf<wisdom::CommitmentMessage>(m), "CommitmentMessage.addressee|300|0..255");
  m.addressee(2);
  m.sender(9);
  EXPECT_EQ(FlawOf<wisdom::CommitmentMessage>(m, team),
            "CommitmentMessage.sender|9|a robot of team ping, 0..4");
  m.sender(1);
  m.requester(1000);
  EXPECT_EQ(FlawOf<wisdom::CommitmentMessage>(m), "CommitmentMessage.requester|1000|0..255");
  m.requester(1);
  m.partner_rank(300);
  EXPECT_EQ(FlawOf<wisdom::CommitmentMessage>(m), "CommitmentMessage.partner_rank|300|0..255");

  idl::RefereeCommand r = Wire(Sample<wisdom::RefereeCommand>());
  r.robot(-1);
  EXPECT_EQ(FlawOf<wisdom::RefereeCommand>(r, team), "");
  r.robot(-2);
  EXPECT_EQ(FlawOf<wisdom::RefereeCommand>(r), "RefereeCommand.robot|-2|-1..255");
  idl::NetState n = Wire(Sample<wisdom::NetStateMessage>());
  n.robot(5000);
  EXPECT_EQ(FlawOf<wisdom::NetStateMessage>(n), "NetState.robot|5000|0..255");
  idl::GroundTruth g = Wire(Sample<GroundTruth>());
  g.ball().held_by_robot(-7);
  EXPECT_EQ(FlawOf<GroundTruth>(g), "GroundTruth.ball.held_by_robot|-7|-1..255");
}

TEST(ConversionsTest, StampsFarAheadOfTheReceiverAreRefused) {
  Limits limits;
  limits.latest_stamp = wisdom::Seconds(10);
  idl::WorldInfo w = Wire(Sample<wisdom::WorldInfo>());
  w.stamp_ns(wisdom::Seconds(10).count());
  w.pass_outlook().at_ns(wisdom::Seconds(11).count());
  EXPECT_THAT(FlawOf<wisdom::WorldInfo>(w, limits), HasSubstr("WorldInfo.pass_outlook.at_ns|"));
  w.pass_outlook().at_ns(wisdom::Seconds(9).count());
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w, limits), "");
  w.stamp_ns(wisdom::Seconds(10).count() + 1);
  EXPECT_EQ(FlawOf<wisdom::WorldInfo>(w, limits),
            "WorldInfo.stamp_ns|10000000001|at most 10000000000 (the receiver's clock plus the "
            "lead it allows)");
  idl::RefereeCommand r = Wire(Sample<wisdom::RefereeCommand>());
  r.stamp_ns(wisdom::Seconds(11).count());
  EXPECT_THAT(FlawOf<wisdom::RefereeCommand>(r, limits), HasSubstr("RefereeCommand.stamp_ns|"));
  // The simulator's clock is the receivers' clock: never ahead of it.
  idl::SimClock s = Wire(Sample<SimClockTick>());
  s.sim_time_ns(wisdom::Seconds(1000).count());
  EXPECT_EQ(FlawOf<SimClockTick>(s, limits), "");
}

TEST(ConversionsTest, CameraFramesMustHoldTheirPixels) {
  idl::CameraFrame f = Wire(Sample<wisdom::CameraFrame>());
  f.data().pop_back();
  EXPECT_THAT(FlawOf<wisdom::CameraFrame>(f), HasSubstr("CameraFrame.data|"));
  f = Wire(Sample<wisdom::CameraFrame>());
  f.encoding("yuv9");
  EXPECT_EQ(FlawOf<wisdom::CameraFrame>(f), "CameraFrame.encoding|'yuv9'|rgb8, bgr8 or mono8");
}

}  // namespace
}  // namespace petrel::comms::internal
