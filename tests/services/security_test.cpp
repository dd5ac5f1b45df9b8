// DDS Security with real processes on loopback (docs/security.md): the PKI is
// made by deploy/security/make-pki.sh in the test's directory; petrel-bus,
// simworld, petrel-robot and petrel-refbox use it with --security.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "petrel/testing/domains.h"
#include "petrel/testing/subprocess.h"

namespace petrel {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using testing::BinPath;
using testing::Subprocess;
namespace domains = testing::domains;

std::string OutDir() {
  const std::string dir = std::string(PETREL_BINARY_DIR) + "/test-output/security_test";
  std::filesystem::create_directories(dir);
  return dir;
}

// petrel-bus on @p domain as robot @p robot of cyan; with @p identity, secured
// with the suite's PKI ("robot" = the robot's own identity).
std::vector<std::string> Bus(int domain, int robot, const std::string& identity,
                             std::vector<std::string> rest);

class SecurityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pki_ = OutDir() + "/pki";
    std::filesystem::remove_all(pki_);
    Subprocess make({"bash", std::string(PETREL_SOURCE_DIR) + "/deploy/security/make-pki.sh",
                     "--out", pki_, "--team", "cyan", "--team", "magenta", "--robots", "0-1",
                     "--days", "2", "--key", "ec"});
    made_ = make.Wait(60s) == std::optional<int>(0);
  }
  void SetUp() override { ASSERT_TRUE(made_) << "make-pki.sh failed (see its output above)"; }

 public:
  static std::string pki_;
  static bool made_;
};
std::string SecurityTest::pki_;
bool SecurityTest::made_ = false;

std::vector<std::string> Bus(int domain, int robot, const std::string& identity,
                             std::vector<std::string> rest) {
  std::vector<std::string> argv = {BinPath("petrel-bus"),
                                   "--domain",
                                   std::to_string(domain),
                                   "--team",
                                   "cyan",
                                   "--robot",
                                   std::to_string(robot),
                                   "--transport",
                                   "loopback"};
  if (!identity.empty()) {
    argv.insert(argv.end(), {"--security", SecurityTest::pki_});
    if (identity != "robot") argv.insert(argv.end(), {"--identity", identity});
  }
  argv.insert(argv.end(), rest.begin(), rest.end());
  return argv;
}

// The samples a listener printed (its "sample" objects), reading to the end of
// its output: call after it exited or was terminated. Fast DDS's own log lines
// (on stdout, not JSON) are skipped.
std::vector<json> Samples(Subprocess* listener) {
  while (listener->ReadLine(2s)) {
  }
  std::vector<json> out;
  for (const std::string& line : listener->lines()) {
    if (line.empty() || line.front() != '{') continue;
    const json j = json::parse(line);
    if (j.contains("sample")) out.push_back(j.at("sample"));
  }
  return out;
}

int CountFrom(const std::vector<json>& samples, int robot) {
  int n = 0;
  for (const json& s : samples) n += s.at("robot") == robot ? 1 : 0;
  return n;
}

// Robot 0 of cyan, secured, and robot 1 of an outsider without credentials both
// publish WorldInfo in cyan's partition while a secured teammate and an outsider
// listen: each side hears its own kind only.
TEST_F(SecurityTest, AnUnauthenticatedParticipantHearsNothingAndInjectsNothing) {
  const int d = domains::kSecurityOutsider;
  Subprocess teammate(Bus(d, 1, "robot", {"listen", "--topic", "world_info"}));
  ASSERT_TRUE(teammate.WaitForLine("ready", 30s));
  Subprocess outsider(Bus(d, 1, "", {"listen", "--topic", "world_info"}));
  ASSERT_TRUE(outsider.WaitForLine("ready", 30s));

  // The outsider injects: it matches its fellow outsider only.
  Subprocess inject(Bus(d, 1, "",
                        {"publish", "world_info", "--json", R"({"team":"cyan","robot":1})",
                         "--count", "20", "--rate", "50", "--wait-readers", "1"}));
  EXPECT_EQ(inject.Wait(60s), 0);
  // The secured robot publishes once its teammate's reader matched.
  Subprocess secured(Bus(d, 0, "robot",
                         {"publish", "world_info", "--json", R"({"team":"cyan","robot":0})",
                          "--count", "20", "--rate", "50", "--wait-readers", "1"}));
  EXPECT_EQ(secured.Wait(60s), 0);
  // Both publishers are done (the outsider's first): wait until the teammate
  // heard the secured samples (best effort: all 20 unless one was lost), then
  // stop both listeners.
  int heard = 0;
  while (heard < 20 && teammate.WaitForLine("\"robot\":0", heard == 0 ? 30s : 3s)) ++heard;
  EXPECT_GT(heard, 0);
  teammate.Terminate();
  outsider.Terminate();
  const std::vector<json> inside = Samples(&teammate);
  const std::vector<json> outside = Samples(&outsider);
  EXPECT_GT(CountFrom(inside, 0), 0) << "the secured teammate heard nothing of its team";
  EXPECT_EQ(CountFrom(inside, 1), 0) << "the outsider's samples reached the secured team";
  EXPECT_GT(CountFrom(outside, 1), 0) << "the outsiders did not hear each other";
  EXPECT_EQ(CountFrom(outside, 0), 0) << "the secured team's samples reached the outsider";
}

// A robot's identity may read the referee topic but not write it: its writer
// is refused when it is created, and petrel-bus says so (exit 2) before any
// sample; the referee's identity then gets its STOP through to the same robot.
TEST_F(SecurityTest, ARobotIdentityCannotPublishARefereeCommand) {
  const int d = domains::kSecurityReferee;
  Subprocess robot(Bus(d, 1, "robot", {"listen", "--topic", "referee", "--count", "1"}));
  ASSERT_TRUE(robot.WaitForLine("ready", 30s));

  Subprocess forger(
      Bus(d, 0, "robot", {"publish", "referee", "--json", R"({"command":"STOP","sequence":666})"}));
  EXPECT_EQ(forger.Wait(60s), 2);
  while (forger.ReadLine(1s)) {
  }
  for (const std::string& line : forger.lines()) {
    EXPECT_EQ(line.find("matched"), std::string::npos) << "the forger's writer was created";
  }

  Subprocess referee(Bus(d, 0, "referee",
                         {"publish", "referee", "--json", R"({"command":"STOP","sequence":7})",
                          "--wait-readers", "1", "--linger", "1"}));
  EXPECT_EQ(referee.Wait(60s), 0);
  ASSERT_EQ(robot.Wait(30s), 0) << "the referee's STOP did not arrive";
  const std::vector<json> got = Samples(&robot);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].at("command"), "STOP");
  EXPECT_EQ(got[0].at("sequence"), 7);
}

// A 2 v 2 simulated match, every process secured with its own identity
// (simulator, robot-TEAM-N, referee): the referee's script reaches the end and
// every robot stops because the game is over, having heard the referee's
// commands (5 of the 6 at least: a keep-last-1 writer may replace one) and its
// teammate. Transport "udp-loopback" (UDP on 127.0.0.1, no shared memory):
// with shared memory alone Fast DDS 2.9.1 left some pair unauthenticated for
// good in 2 of 6 such matches, and with UDP plus shared memory ("loopback") in
// one CI run of a loaded 2-core machine (docs/security.md, Limits).
TEST_F(SecurityTest, ASecuredSimulatedMatchPlaysToTheEnd) {
  const std::string d = std::to_string(domains::kSecurityMatch);
  const std::string script = OutDir() + "/game.txt";
  std::ofstream(script) << "0.0 WELCOME\n0.3 STOP\n0.6 KICKOFF cyan\n1.0 START\n"
                           "6.0 STOP\n6.5 END_GAME\n";
  const std::map<std::string, std::string> env{{"PETREL_TRANSPORT", "udp-loopback"},
                                               {"PETREL_SECURITY", SecurityTest::pki_}};
  Subprocess world({BinPath("simworld"), "--per-team", "2", "--camera", "synthetic", "--rtf", "1",
                    "--transport", "udp-loopback", "--seconds", "120", "--domain", d},
                   env);
  std::vector<std::unique_ptr<Subprocess>> robots;
  for (const char* team : {"cyan", "magenta"}) {
    for (int n = 0; n < 2; ++n) {
      robots.push_back(std::make_unique<Subprocess>(
          std::vector<std::string>{BinPath("petrel-robot"), "--sim", "--domain", d, "--team", team,
                                   "--robot", std::to_string(n), "--start-pose",
                                   n == 0 ? "-5.0,0.0,0" : "-2.0,1.0,0", "--team-size", "2",
                                   "--goalkeeper", "0", "--report", "1"},
          env));
    }
  }
  for (auto& r : robots) ASSERT_TRUE(r->WaitForLine("\"event\":\"status\"", 90s));
  // Once the referee has authenticated every robot (a handshake per pair).
  Subprocess referee({BinPath("petrel-refbox"), "--domain", d, "--script", script,
                      "--exit-when-done", "--wait-for", "4", "--wait-s", "60"},
                     env);
  for (auto& r : robots) {
    const auto summary = r->WaitForLine("\"event\":\"summary\"", 90s);
    ASSERT_TRUE(summary.has_value()) << "a robot did not finish";
    const json j = json::parse(*summary);
    SCOPED_TRACE(j.at("team").get<std::string>() + "/" + std::to_string(j.at("robot").get<int>()));
    EXPECT_EQ(j.at("stopped"), "end of the game");
    EXPECT_GE(j.at("referee_commands").get<int>(), 5);
    EXPECT_EQ(j.at("teammates_heard").size(), 1u);
    EXPECT_EQ(r->Wait(30s), 0);
  }
  EXPECT_EQ(referee.Wait(30s), 0);
}

}  // namespace
}  // namespace petrel
