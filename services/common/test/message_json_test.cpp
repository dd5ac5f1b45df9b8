// Tests for services/common/src/message_json.cpp.
#include "petrel/services/message_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/testing/sample_messages.h"

namespace petrel::services {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

template <typename T>
class MessageJsonTest : public ::testing::Test {};

using Messages =
    ::testing::Types<wisdom::WorldInfo, wisdom::CommitmentMessage, wisdom::RefereeCommand,
                     wisdom::WheelVelocityCommand, wisdom::KickerCommand,
                     wisdom::BallHandlerCommand, wisdom::OdometryReading, wisdom::CameraDetections,
                     comms::SimClockTick, comms::GroundTruth, wisdom::NetStateMessage,
                     comms::BallPlacement, comms::SimTickDone>;
TYPED_TEST_SUITE(MessageJsonTest, Messages);

TYPED_TEST(MessageJsonTest, RoundTripsEveryField) {
  const TypeParam dut = testing::Sample<TypeParam>(3);
  const json j = dut;
  EXPECT_EQ(j.get<TypeParam>(), dut) << j.dump();
}

TEST(MessageJsonTest, WorldInfoKnownSyncFlagsByName) {
  wisdom::WorldInfo info;
  info.sync.set(wisdom::SyncFlag::kPassDone);
  const json j = info;
  EXPECT_EQ(j["sync"], json::array({"PassDone"}));
}

TEST(MessageJsonTest, CameraFrameIsSummarizedAndFilled) {
  const json j = json::parse(R"({"width": 4, "height": 2, "encoding": "mono8", "fill": 9})");
  const auto frame = j.get<wisdom::CameraFrame>();
  EXPECT_EQ(frame.data, std::vector<std::uint8_t>(8, 9));
  const json back = frame;
  EXPECT_EQ(back["bytes"], 8);
  EXPECT_EQ(back["byte_sum"], 72);
}

TEST(MessageJsonTest, UnknownKeyIsAnErrorNamingIt) {
  const json j = json::parse(R"({"team": "cyan", "robott": 3})");
  EXPECT_THAT([&] { (void)j.get<wisdom::WorldInfo>(); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("unknown key 'robott'")));
}

TEST(MessageJsonTest, WrongTypeIsAnErrorNamingTheKey) {
  const json j = json::parse(R"({"robot": "three"})");
  EXPECT_THAT([&] { (void)j.get<wisdom::WorldInfo>(); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("WorldInfo.robot")));
}

TEST(MessageJsonTest, UnknownEnumNameListsTheKnownOnes) {
  const json j = json::parse(R"({"command": "KICK_OFF"})");
  EXPECT_THAT([&] { (void)j.get<wisdom::RefereeCommand>(); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("KICKOFF")));
}

}  // namespace
}  // namespace petrel::services
