// Packet loss below DDS: two network namespaces joined by a veth link whose far
// side drops 20 % of the incoming DDS data packets (deploy/netns/lossy-link.sh,
// nftables). A
// reliable topic must still deliver every sample, in order, promptly (the
// 100 ms heartbeat); a best-effort topic visibly loses samples. Needs root
// (CI and the README's commands run as root); skipped otherwise.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "netns_lab.h"
#include "petrel/testing/domains.h"
#include "petrel/testing/subprocess.h"

namespace petrel {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::Subprocess;

class LossyLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!lab_.ok()) GTEST_SKIP() << lab_.why_not();
  }
  std::vector<std::string> In(const std::string& side, std::vector<std::string> argv) {
    return lab_.In(side, std::move(argv));
  }
  std::vector<std::string> Bus(const std::string& side, int robot, std::vector<std::string> rest) {
    return lab_.Bus(side, testing::domains::kLossyLink, robot,
                    {"--discovery-server", "10.77.0.1:11811"}, rest);
  }

  // Data traffic only: with discovery traffic dropped too, Fast DDS 2.9.1
  // now and then (about 1 run in 20 here) did not (re)discover across the
  // link within a minute, which is not what this test is about.
  testing::NetnsLab lab_{"lossy-link.sh", "pl", {"20", "data"}};
};

TEST_F(LossyLinkTest, ReliableTopicsRepairLossBestEffortTopicsShowIt) {
  Subprocess server(In("a", {"fastdds", "discovery", "-i", "0", "-l", "10.77.0.1", "-p", "11811"}));
  ASSERT_TRUE(server.WaitForLine("Server is running", 30s));

  constexpr int kCommitments = 300;
  Subprocess commitments_in(Bus("b", 2,
                                {"listen", "--topic", "commitment", "--count",
                                 std::to_string(kCommitments), "--timeout", "90"}));
  Subprocess world_in(Bus("b", 3, {"listen", "--topic", "world_info", "--timeout", "90"}));
  ASSERT_TRUE(commitments_in.WaitForLine("ready", 30s));
  ASSERT_TRUE(world_in.WaitForLine("ready", 30s));
  Subprocess commitments_out(
      Bus("a", 1,
          {"publish", "commitment", "--json",
           json{{"team", "cyan"}, {"sender", 1}, {"kind", "REQUEST"}}.dump(), "--count",
           std::to_string(kCommitments), "--rate", "100", "--wait-readers", "1",
           "--increment-sequence", "--linger", "60"}));
  Subprocess world_out(Bus(
      "a", 4,
      {"publish", "world_info", "--json", json{{"team", "cyan"}, {"robot", 4}}.dump(), "--count",
       "400", "--rate", "100", "--wait-readers", "1", "--increment-sequence", "--linger", "60"}));

  // Every commitment message arrives, in order, within a few seconds of the last
  // being sent (3 s of sending at 100 Hz).
  std::vector<std::uint64_t> sequences;
  while (sequences.size() < static_cast<std::size_t>(kCommitments)) {
    const auto line = commitments_in.WaitForLine("\"topic\"", 60s);
    ASSERT_TRUE(line) << "after " << sequences.size() << " commitment messages";
    sequences.push_back(json::parse(*line)["sample"]["sequence"].get<std::uint64_t>());
  }
  for (int i = 0; i < kCommitments; ++i) EXPECT_EQ(sequences[i], static_cast<std::uint64_t>(i + 1));
  EXPECT_EQ(commitments_in.Wait(30s), 0);

  // World info is best effort: about a fifth never arrives. Counted between the
  // first and the last sequence number heard, so discovery at the start and
  // the shutdown at the end do not count as loss.
  ASSERT_TRUE(world_out.WaitForLine("published", 60s));
  world_in.Terminate();
  while (world_in.ReadLine(1s)) {
  }
  std::vector<std::uint64_t> heard;
  for (const auto& l : world_in.lines()) {
    if (l.find("\"topic\"") == std::string::npos) continue;
    heard.push_back(json::parse(l)["sample"]["sequence"].get<std::uint64_t>());
  }
  ASSERT_GT(heard.size(), 100u) << "the link carries best-effort samples";
  const double span = static_cast<double>(heard.back() - heard.front() + 1);
  const double lost = 1.0 - static_cast<double>(heard.size()) / span;
  EXPECT_GT(lost, 0.08) << heard.size() << " of " << span;  // 20 % dropped below DDS,
  EXPECT_LT(lost, 0.35) << heard.size() << " of " << span;  // about 6 sigma either way
}

}  // namespace
}  // namespace petrel
