// Unit tests of the RefBox protocol library: the bounded framer, the command
// frames both ways, the team address table and host:port options.
#include "petrel/refbox/protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "referee_script.h"

namespace petrel::refbox {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using wisdom::RefereeCommandKind;

std::string Nul(const std::string& s) {
  return s + '\0';
}

TEST(NulFramerTest, SplitsFramesAcrossFeeds) {
  NulFramer framer;
  EXPECT_TRUE(framer.Feed(R"({"command": "ST)").empty());
  EXPECT_EQ(framer.buffered(), 15u);
  const auto frames = framer.Feed(Nul(R"(OP"})") + Nul(R"({"command":"START"})") + "{");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0], R"({"command": "STOP"})");
  EXPECT_EQ(frames[1], R"({"command":"START"})");
  EXPECT_EQ(framer.buffered(), 1u);
  // A bare NUL is an empty frame (the bridge takes it for a keep-alive).
  EXPECT_THAT(framer.Feed(std::string("}\0\0", 3)), ::testing::ElementsAre("{}", ""));
}

TEST(NulFramerTest, AFrameAtTheBoundIsKeptOneByteMoreIsDroppedOnce) {
  NulFramer framer(8);
  std::vector<std::string> errors;
  EXPECT_THAT(framer.Feed(Nul("12345678"), &errors), ::testing::ElementsAre("12345678"));
  EXPECT_TRUE(errors.empty());
  // 9 bytes, then the next frame is read normally.
  EXPECT_THAT(framer.Feed(Nul("123456789") + Nul("ok"), &errors), ::testing::ElementsAre("ok"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0], HasSubstr("passed 8 bytes"));
  EXPECT_THAT(errors[0], HasSubstr("starts 12345678"));
  EXPECT_EQ(framer.oversized_frames(), 1u);
}

TEST(NulFramerTest, TenMegabytesWithoutNulAreReportedOnceAndNeverHeld) {
  NulFramer framer;  // the default bound, 64 KiB
  std::vector<std::string> errors;
  const std::string chunk(4096, 'x');
  std::size_t most = 0;
  for (int i = 0; i < 10 * 256; ++i) {  // 10 MiB in the bridge's 4 KiB reads
    EXPECT_TRUE(framer.Feed(chunk, &errors).empty());
    most = std::max(most, framer.buffered());
  }
  EXPECT_LE(most, kDefaultMaxFrameBytes);
  EXPECT_TRUE(framer.discarding());
  EXPECT_EQ(framer.buffered(), 0u);
  ASSERT_EQ(errors.size(), 1u);  // once, not once per read
  EXPECT_LT(errors[0].size(), 300u);
  // Its NUL ends it; what follows is a frame again.
  EXPECT_THAT(framer.Feed(Nul("x") + Nul(R"({"command":"STOP"})"), &errors),
              ::testing::ElementsAre(R"({"command":"STOP"})"));
  EXPECT_FALSE(framer.discarding());
  EXPECT_EQ(errors.size(), 1u);
  // One 10 MB feed at once: the same.
  NulFramer one;
  EXPECT_THAT(one.Feed(Nul(std::string(10'000'000, 'y')) + Nul("{}"), &errors),
              ::testing::ElementsAre("{}"));
  EXPECT_EQ(errors.size(), 2u);
  EXPECT_EQ(one.buffered(), 0u);
}

TEST(NulFramerTest, ResetForgetsTheUnfinishedFrame) {
  NulFramer framer(4);
  framer.Feed("abc");
  framer.Reset();
  EXPECT_THAT(framer.Feed(Nul("d")), ::testing::ElementsAre("d"));
  framer.Feed("abcdef");
  EXPECT_TRUE(framer.discarding());
  framer.Reset();
  EXPECT_THAT(framer.Feed(Nul("e")), ::testing::ElementsAre("e"));
}

TeamAddresses Cyan() {
  TeamAddresses teams;
  teams.Add("cyan=224.16.32.201");
  return teams;
}

TEST(ParseRefBoxFrameTest, EveryCommandWithItsTargetAndRobot) {
  const TeamAddresses teams = Cyan();
  for (int i = 0; i < wisdom::kNumRefereeCommands; ++i) {
    const auto kind = static_cast<RefereeCommandKind>(i);
    const std::string name = wisdom::RefereeCommandName(kind);
    const auto c = ParseRefBoxFrame(
        R"({"command":")" + name + R"(","targetTeam":"224.16.32.201","robotID":7})", teams);
    EXPECT_EQ(c.command, kind) << name;
    EXPECT_EQ(c.target_team, "cyan") << name;
    EXPECT_EQ(c.robot, wisdom::RefereeCommandNamesRobot(kind) ? 7 : -1) << name;
  }
}

TEST(ParseRefBoxFrameTest, TargetsRobotsAndUnknownFields) {
  const TeamAddresses teams = Cyan();
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"START","targetTeam":""})", teams).target_team, "");
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"START"})", teams).target_team, "");
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"START","targetTeam":null})", teams).target_team, "");
  // An unmapped address that fits on the bus is taken as the team's name.
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"CORNER","targetTeam":"magenta"})", teams).target_team,
            "magenta");
  // A robot command without robotID names no robot; -1 and 32767 are the bounds.
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"IS_ALIVE"})", teams).robot, -1);
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"IS_ALIVE","robotID":-1})", teams).robot, -1);
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"REPAIR","robotID":32767})", teams).robot, 32767);
  // Other commands ignore robotID, whatever it is: a START is never lost to it.
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"START","robotID":70000})", teams).robot, -1);
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"STOP","robotID":"x"})", teams).robot, -1);
  // Fields a later box may add are ignored.
  EXPECT_EQ(ParseRefBoxFrame(R"({"command":"STOP","type":"command","stamp":3})", teams).command,
            RefereeCommandKind::kStop);
}

TEST(ParseRefBoxFrameTest, BadFramesSayWhatWasExpected) {
  const TeamAddresses teams = Cyan();
  auto throws = [&](const std::string& frame, const std::string& what) {
    EXPECT_THAT([&] { ParseRefBoxFrame(frame, teams); },
                ThrowsMessage<std::invalid_argument>(HasSubstr(what)))
        << frame;
  };
  throws("not json", "not JSON");
  throws("", "not JSON");
  throws("[1,2]", "a JSON array, expected an object");
  throws(R"({"targetTeam":""})", "no \"command\" string");
  throws(R"({"command":3})", "no \"command\" string");
  throws(R"({"command":"NAP"})", "unknown command 'NAP'");
  throws(R"({"command":"SUBSTITUTION","robotID":32768})", "robotID 32768 is outside -1..32767");
  throws(R"({"command":"SUBSTITUTION","robotID":-2})", "robotID -2 is outside -1..32767");
  throws(R"({"command":"YELLOW_CARD","robotID":18446744073709551615})", "is outside -1..32767");
  throws(R"({"command":"RED_CARD","robotID":1.5})", "robotID 1.5 is not an integer");
  throws(R"({"command":"RED_CARD","robotID":"3"})", "is not an integer");
  throws(R"({"command":"KICKOFF","targetTeam":")" + std::string(32, 'a') + R"("})",
         "is 32 characters and no --team-address maps it");
  throws(R"({"command":"KICKOFF","targetTeam":7})", "targetTeam is a JSON number");
}

// Found by tests/fuzz (fuzz_refbox_frame): a number JSON cannot hold escaped
// as nlohmann's out_of_range, not the invalid_argument of the contract.
TEST(ParseRefBoxFrameTest, ANumberTooLargeForJsonIsNotJson) {
  const TeamAddresses teams;
  EXPECT_THAT([&] { (void)ParseRefBoxFrame("431e3033333333333333331666666", teams); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("not JSON")));
  EXPECT_THAT([&] { (void)ParseRefBoxFrame(R"({"command":"STOP","robotID":1e400})", teams); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("not JSON")));
}

// Found by tests/fuzz (fuzz_referee_script): a time past the largest double
// (11e308) read as infinity and was accepted.
TEST(RefereeScriptTest, ATimeThatIsNotFiniteIsRefused) {
  for (const char* text :
       {"11e308 FREEKICK m\n", "inf STOP\n", "nan STOP\n", "0 STOP\n1e999 START\n"}) {
    EXPECT_THAT([&] { (void)services::ParseRefereeScript(text, "g.txt"); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("error: time '")))
        << text;
  }
  EXPECT_THAT([] { (void)services::ParseRefereeScript("0 STOP\n1e999 START\n", "g.txt"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "g.txt:2: error: time '1e999' is not a finite number of seconds >= 0")));
}

TEST(FormatRefBoxFrameTest, RoundTripsEveryCommand) {
  const TeamAddresses teams = Cyan();
  for (int i = 0; i < wisdom::kNumRefereeCommands; ++i) {
    wisdom::RefereeCommand c;
    c.command = static_cast<RefereeCommandKind>(i);
    c.target_team = i % 2 ? "cyan" : "";
    c.robot = wisdom::RefereeCommandNamesRobot(c.command) ? 4 : -1;
    const std::string frame = FormatRefBoxFrame(c, teams.AddressOf(c.target_team));
    ASSERT_EQ(frame.back(), '\0');
    const auto parsed = ParseRefBoxFrame(frame.substr(0, frame.size() - 1), teams);
    EXPECT_EQ(parsed, c) << frame;
  }
  wisdom::RefereeCommand start;
  start.command = RefereeCommandKind::kStart;
  EXPECT_EQ(FormatRefBoxFrame(start, ""),
            Nul(R"({"command":"START","robotID":0,"targetTeam":""})"));
  start.robot = 40000;
  EXPECT_THROW(FormatRefBoxFrame(start, ""), std::invalid_argument);
}

TEST(TeamAddressesTest, EntriesAndTheirErrors) {
  TeamAddresses teams = Cyan();
  teams.Add("magenta=224.16.32.202");
  EXPECT_EQ(*teams.NameOf("224.16.32.202"), "magenta");
  EXPECT_EQ(teams.NameOf("224.16.32.203"), nullptr);
  EXPECT_EQ(teams.AddressOf("cyan"), "224.16.32.201");
  EXPECT_EQ(teams.AddressOf("yellow"), "yellow");
  auto throws = [&](const std::string& entry, const std::string& what) {
    EXPECT_THAT([&] { teams.Add(entry); }, ThrowsMessage<std::invalid_argument>(HasSubstr(what)))
        << entry;
  };
  throws("cyan", "expected name=address");
  throws("=224.1.1.1", "expected name=address");
  throws("cyan=", "expected name=address");
  throws(std::string(32, 'n') + "=1.2.3.4", "must be 1..31 characters");
  throws("a b=1.2.3.4", "without spaces");
  throws("x=1.2.3.4 5", "the address must be");
  throws("x=224.16.32.201", "already team cyan's");
  throws("cyan=1.2.3.4", "already has address 224.16.32.201");
}

TEST(ParseHostPortTest, AcceptsHostPortAndExplainsTheRest) {
  const HostPort a = ParseHostPort("127.0.0.1:28097", "--bridge");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 28097);
  EXPECT_EQ(ParseHostPort("refbox.local:1", "--bridge").host, "refbox.local");
  EXPECT_EQ(ParseHostPort("h:65535", "--bridge").port, 65535);
  auto throws = [](const std::string& text, const std::string& what) {
    EXPECT_THAT([&] { ParseHostPort(text, "--bridge"); },
                ThrowsMessage<std::invalid_argument>(HasSubstr(what)))
        << text;
  };
  throws("h:abc", "--bridge 'h:abc': port 'abc' is not a number in 1..65535");
  throws("h:70000", "port 70000 is outside 1..65535");
  throws("h:0", "port 0 is outside 1..65535");
  throws("h:", "the port is missing");
  throws("h", "expected host:port");
  throws(":28097", "the host is missing");
  throws("h:-1", "is not a number");
  throws("h:99999999999", "is not a number");
}

TEST(ExcerptTest, KeepsTheStartAndEscapesControlBytes) {
  EXPECT_EQ(Excerpt("abc"), "abc");
  EXPECT_EQ(Excerpt(std::string("a\nb\x01", 4)), "a\\x0ab\\x01");
  EXPECT_EQ(Excerpt(std::string(1000, 'z'), 5), "zzzzz... (1000 bytes)");
}

}  // namespace
}  // namespace petrel::refbox
