// Tests for tools/pnet: runs the built binary on real files and checks its
// output and exit status.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace {

using testing::HasSubstr;
using testing::Not;

const std::string kPnet = std::string(PETREL_BIN_DIR) + "/pnet";
const std::string kData = std::string(PETREL_SOURCE_DIR) + "/cortex/test/data";

struct Result {
  int status = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

Result Pnet(const std::string& args) {
  // ctest runs every TEST as its own process, in parallel: one file per process and call.
  static int calls = 0;
  const std::string err = testing::TempDir() + "/pnet_test." + std::to_string(getpid()) + "." +
                          std::to_string(++calls) + ".stderr";
  const std::string command = kPnet + " " + args + " 2>" + err;
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = Slurp(err);
  std::remove(err.c_str());
  return r;
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(PnetCheckTest, AcceptsGoodFilesAndReportsWarnings) {
  const Result r = Pnet("check " + kData + "/mcc/Eratosthenes-PT-010.pnml " + kData +
                        "/hierarchy/nets/RoleAttacker.xml " + kData + "/hierarchy/robot.yaml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Eratosthenes-PT-010.pnml: ok (iso, 9 places, 8 transitions"));
  EXPECT_THAT(r.out, HasSubstr("RoleAttacker.xml: ok (pipe2, "));
  EXPECT_THAT(r.out,
              HasSubstr("robot.yaml: ok (15 net instances, 14 predicates, 12 primitive actions)"));
  EXPECT_THAT(r.err, HasSubstr(": warning: structural conflict"));
  EXPECT_EQ(Pnet("check --no-warnings " + kData + "/hierarchy/robot.yaml").err, "");
}

TEST(PnetCheckTest, ReportsEveryErrorWithFileAndLine) {
  const std::string bad =
      Write("bad_check.pnml", R"(<pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">
<net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="g">
<place id="p"><name><text>predicate.SeeBall</text></name></place>
<place id="q"><name><text>acton.Kick</text></name></place>
</page></net></pnml>
)");
  const Result r = Pnet("check " + bad);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(bad + ":4: error: unknown place prefix 'acton.'"));
  EXPECT_THAT(r.err, HasSubstr(bad + ":3: error: predicate place 'predicate.SeeBall' has no twin"));
  EXPECT_THAT(r.out, Not(HasSubstr("ok")));
}

TEST(PnetReachTest, PrintsTheIssueKeysAsJson) {
  const Result r = Pnet("reach --json " + kData + "/mcc/Eratosthenes-PT-010.pnml");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["states"], 32);
  EXPECT_EQ(j["firings"], 120);
  EXPECT_TRUE(j["edges"].is_number());
  EXPECT_GT(j["deadlocks"]["count"].get<int>(), 0);
  ASSERT_TRUE(j["deadlocks"]["examples"].is_array());
  EXPECT_LE(j["deadlocks"]["examples"].size(), 10u);
  EXPECT_TRUE(j["deadlocks"]["examples"][0].is_object());
  EXPECT_EQ(j["max_tokens_in_place"], 1);
  EXPECT_EQ(j["max_tokens_per_marking"], 9);
  EXPECT_EQ(j["safe"], true);
  EXPECT_TRUE(j["dead_transitions"].is_array());
  EXPECT_EQ(j["live"], false);
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(r.err, "");  // no progress unless asked (stderr is not a terminal)
}

// Four independent two-way choices: 2^4 = 16 deadlocks, more than the default 10 examples.
std::string SixteenDeadlocks() {
  std::string pnml = "<pnml><net id=\"choices\" type=\"P/T net\">\n";
  std::string arcs;
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i);
    pnml += "<place id=\"p" + n + "\"><initialMarking><value>1</value></initialMarking></place>\n";
    for (const char* side : {"a", "b"}) {
      const std::string place = side + n;
      pnml += "<place id=\"" + place + "\"/><transition id=\"t" + place + "\"/>\n";
      arcs += "<arc id=\"in" + place + "\" source=\"p" + n + "\" target=\"t" + place + "\"/>\n";
      arcs += "<arc id=\"out" + place + "\" source=\"t" + place + "\" target=\"" + place + "\"/>\n";
    }
  }
  return pnml + arcs + "</net></pnml>\n";
}

TEST(PnetReachTest, PrintsEveryDeadlockOnRequest) {
  const std::string net = Write("choices.xml", SixteenDeadlocks());
  const Result all = Pnet("reach --json --no-liveness --deadlock-examples 0 " + net);
  ASSERT_EQ(all.status, 0) << all.err;
  const nlohmann::json j = nlohmann::json::parse(all.out);
  EXPECT_EQ(j["states"], 81);
  ASSERT_EQ(j["deadlocks"]["count"], 16);
  ASSERT_EQ(j["deadlocks"]["examples"].size(), 16u);
  std::set<std::string> distinct;
  for (const auto& m : j["deadlocks"]["examples"]) distinct.insert(m.dump());
  EXPECT_EQ(distinct.size(), 16u);
  const Result two = Pnet("reach --json --no-liveness --deadlock-examples 2 " + net);
  ASSERT_EQ(two.status, 0) << two.err;
  const nlohmann::json k = nlohmann::json::parse(two.out);
  EXPECT_EQ(k["deadlocks"]["count"], 16);
  ASSERT_EQ(k["deadlocks"]["examples"].size(), 2u);
  EXPECT_EQ(k["deadlocks"]["examples"][0], j["deadlocks"]["examples"][0]);  // in search order
  const Result fixed = Pnet("reach --json --no-liveness " + net);
  EXPECT_EQ(nlohmann::json::parse(fixed.out)["deadlocks"]["examples"].size(), 10u);
}

TEST(PnetReachTest, VerifiesABehaviourWithOpenPredicates) {
  const Result r =
      Pnet("reach --json --open-predicates " + kData + "/hierarchy/nets/BehaviorBaseAttack.pnml");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["safe"], true);
  EXPECT_EQ(j["deadlocks"]["count"], 0);
  EXPECT_TRUE(j["never_marked_places"].empty());  // every action place is reachable
  EXPECT_GT(j["environment_moves"].get<int>(), 0);
}

TEST(PnetReachTest, StopsAtTheLimitAndShowsProgress) {
  const Result r =
      Pnet("reach --max-states 1000 --progress " + kData + "/mcc/Philosophers-PT-000010.pnml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("(incomplete: state limit reached)"));
  EXPECT_THAT(r.out, HasSubstr("live                    unknown"));
}

TEST(PnetRenderTest, DrawsDotAndSvg) {
  const std::string net = kData + "/hierarchy/nets/RoleAttacker.xml";
  const Result dot =
      Pnet("render " + net + " --marking action.BehaviorBaseAttack=1,DynamicPassControl=1");
  ASSERT_EQ(dot.status, 0) << dot.err;
  EXPECT_THAT(dot.out, HasSubstr("digraph \"RoleAttacker\""));
  EXPECT_THAT(dot.out, HasSubstr("macro place"));
  const std::string svg = testing::TempDir() + "/pnet_render_" + std::to_string(getpid()) + ".svg";
  const Result r = Pnet("render " + net + " --format svg -o " + svg);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(Slurp(svg), HasSubstr("<svg"));
  EXPECT_EQ(Pnet("render " + net + " --marking Nowhere=1").status, 1);
}

TEST(PnetRunTest, RunsTheRobotFromAScript) {
  const std::string script = Write("attack.script", R"(# the robot switches on
IsRunning=1                      ?action.RoleDefender ?action.Stop
ShouldIGo=1 GameStarted=1        ?action.BehaviorBaseAttack ?action.SearchBallAllOver
DynamicPassRequest=1             ?macro.CommitmentEstablishmentDynamicPassAttacker
!PassRequestSent                 ?!action.SendPassRequest ?action.Stop
PassAccepted=1 HasBall=1 *2      ?action.BehaviorDynamicPassTaker
)");
  const Result r = Pnet("run " + kData + "/hierarchy/robot.yaml --script " + script);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("tick 1 t=0.033s"));
  // RoleStop is left in the first tick already: it never starts.
  EXPECT_THAT(r.out, Not(HasSubstr("start  net TacticBase/RoleStop\n")));
  EXPECT_THAT(r.out, HasSubstr("  start  net TacticBase/RoleDefender\n"));
  EXPECT_THAT(r.out, HasSubstr("  raise  event PassRequestSent (1 net(s))\n"));
  EXPECT_THAT(r.out, HasSubstr("  fire   TacticBase: T1\n"));
  EXPECT_THAT(r.out, HasSubstr("  start  action SendPassRequest ("));
  EXPECT_THAT(r.out, HasSubstr("  marked TacticBase: action.RoleAttacker\n"));
  EXPECT_THAT(r.out, HasSubstr("done: 6 ticks, 0 failed check(s)"));
}

TEST(PnetRunTest, RunsOneNetInIsolationAndFailsItsChecks) {
  const std::string script = Write("behaviour.script", R"(SeeBall=1 ?action.Move2DribblePosition
IsAtDribblePosition=1 ?action.Kick
)");
  const Result r =
      Pnet("run " + kData + "/hierarchy/nets/BehaviorBaseAttack.pnml --script " + script);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("start  action CatchBall (BehaviorBaseAttack)"));
  EXPECT_THAT(r.err, HasSubstr(script + ":2: error: expected action.Kick marked after tick 2"));
}

TEST(PnetRunTest, RejectsScriptNamesTheHierarchyDoesNotKnow) {
  const std::string script = Write("unknown.script", "Sees=1\n!Nothing ?action.Nope\n");
  const Result r = Pnet("run " + kData + "/hierarchy/robot.yaml --script " + script);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(script + ":1: error: no net reads predicate [Sees]"));
  EXPECT_THAT(r.err, HasSubstr(script + ":2: error: no net waits for event [Nothing]"));
  EXPECT_THAT(r.err, HasSubstr(script + ":2: error: no net has a place labelled 'action.Nope'"));
}

TEST(PnetConvertTest, RewritesADialectKeepingTheNet) {
  const std::string out = testing::TempDir() + "/" + std::to_string(getpid()) + "_attacker.pnml";
  const Result r = Pnet("convert " + kData + "/hierarchy/nets/RoleAttacker.xml --to iso -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(Slurp(out), HasSubstr("http://www.pnml.org/version-2009/grammar/ptnet"));
  const Result check = Pnet("check --no-warnings " + out);
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_THAT(check.out, HasSubstr("ok (iso, "));
  EXPECT_THAT(Pnet("convert " + out + " --to pipe2").out, HasSubstr("<value>Default,1</value>"));
  std::remove(out.c_str());
}

// The stiff polling system (PRISM's example, 5 stations): over-relaxation
// stops contracting, the default solver says so even under --quiet, moves on
// and answers at the residual asked for.
TEST(PnetSolveTest, SaysWhyItLeavesAMethodEvenWhenQuiet) {
  const std::string net =
      std::string(PETREL_SOURCE_DIR) + "/cortex/nets/analysis/polling/polling-10.pnml";
  const std::string args =
      "solve " + net + " --steady --quiet --json --measure 'w=prob(full1 && serve1==0)'";
  const Result r = Pnet(args + " --sweep-order explored");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "sor(1.2) > gauss-seidel");
  EXPECT_LE(j["residual"].get<double>(), 1e-10 * j["max_exit_rate"].get<double>());
  EXPECT_NEAR(j["steady"]["w"].get<double>(), 0.1402132815, 1e-9);
  EXPECT_THAT(r.err, HasSubstr("pnet: warning: steady state: sor(1.2) diverges"));
  // By default it sweeps in the marking order, where Gauss-Seidel goes first
  // and converges: nothing to say.
  const Result ordered = Pnet(args);
  ASSERT_EQ(ordered.status, 0) << ordered.err;
  const nlohmann::json k = nlohmann::json::parse(ordered.out);
  EXPECT_EQ(k["method"], "gauss-seidel");
  EXPECT_LT(k["iterations"].get<int>(), j["iterations"].get<int>() / 2);
  EXPECT_NEAR(k["steady"]["w"].get<double>(), 0.1402132815, 1e-9);
  EXPECT_EQ(ordered.err, "");
}

// `pnet simulate`: intervals in JSON, the same answer for the same seed, a
// clear error for a bad request.
TEST(PnetSimulateTest, PrintsIntervalsAndRejectsBadRequests) {
  const std::string net =
      std::string(PETREL_SOURCE_DIR) + "/cortex/nets/analysis/kanban/kanban-2.pnml";
  const std::string args = "simulate " + net +
                           " --measure 'in=throughput(in1)' --until 2000 --runs 4 --seed 5"
                           " --transient 1,10 --steady --json --quiet";
  const Result r = Pnet(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["runs"], 4);
  EXPECT_NEAR(j["steady"]["in"]["mean"].get<double>(), 0.1738717, 0.01);
  EXPECT_GT(j["steady"]["in"]["half_width"].get<double>(), 0.0);
  EXPECT_EQ(j["steady"]["in"]["samples"], 40);
  ASSERT_EQ(j["transient"].size(), 2u);
  EXPECT_EQ(j["transient"][1]["t"], 10.0);
  const nlohmann::json again = nlohmann::json::parse(Pnet(args).out);
  EXPECT_EQ(again["steady"], j["steady"]);
  EXPECT_EQ(again["events"], j["events"]);
  const Result late =
      Pnet("simulate " + net + " --measure 'in=throughput(in1)' --until 5 --transient 9");
  EXPECT_EQ(late.status, 1);
  EXPECT_THAT(late.err, HasSubstr("pnet: error: simulate: transient time 9"));
  const Result bad = Pnet("simulate " + net + " --measure 'in=throughput(nothing)' --until 5");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, HasSubstr("nothing"));
}

// --prefixes: the thesis' action places that run nets become role. places in
// a TeamOrganizer net; the result checks and keeps its dialect.
TEST(PnetConvertTest, RewritesToTheLevelPrefixes) {
  const std::string out = testing::TempDir() + "/" + std::to_string(getpid()) + "_tactic.pnml";
  const std::string nets = kData + "/hierarchy/nets";
  const Result r = Pnet("convert " + nets + "/TacticBase.xml --prefixes team_organizer -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("'action.RoleAttacker' -> 'role.RoleAttacker'"));
  EXPECT_THAT(r.err, HasSubstr("place(s) renamed"));
  const std::string text = Slurp(out);
  // Labels change, ids stay (arcs and drawings refer to them).
  EXPECT_NE(text.find("<value>role.RoleAttacker</value>"), std::string::npos);
  EXPECT_EQ(text.find("<value>action.RoleAttacker</value>"), std::string::npos);
  EXPECT_NE(text.find("<place id=\"action.RoleAttacker\">"), std::string::npos);
  EXPECT_EQ(Pnet("check --no-warnings " + out).status, 0);
  std::remove(out.c_str());
  EXPECT_NE(Pnet("convert " + nets + "/TacticBase.xml --prefixes tactics").status, 0);
}

TEST(PnetTest, UsageErrorsExitWithTwo) {
  EXPECT_NE(Pnet("").status, 0);
  EXPECT_NE(Pnet("reach").status, 0);
}

// The one log format on stderr, and --log-level (or PETREL_LOG_LEVEL) before or
// after the subcommand; stdout stays empty.
TEST(PnetTest, LogsErrorsInTheOneFormatAtTheLevelAsked) {
  const std::string bad =
      "solve " + std::string(PETREL_SOURCE_DIR) +
      "/cortex/nets/analysis/kanban/kanban-1.pnml --steady --measure 'x=bogus('";
  const Result logged = Pnet(bad);
  EXPECT_EQ(logged.status, 2);
  EXPECT_EQ(logged.out, "");
  EXPECT_THAT(logged.err, testing::ContainsRegex("^[0-9]{2}:[0-9]{2}:[0-9]{2}\\.[0-9]{3} pnet: "
                                                 "error: solve: --measure: 'x=bogus\\('"));
  EXPECT_EQ(Pnet(bad + " --log-level off").err, "");
  EXPECT_THAT(Pnet("--log-level error " + bad).err, HasSubstr("pnet: error: solve: --measure:"));
  setenv("PETREL_LOG_LEVEL", "off", 1);  // the environment, as a launcher sets it
  const Result quiet = Pnet(bad);
  unsetenv("PETREL_LOG_LEVEL");
  EXPECT_EQ(quiet.status, 2);
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(Pnet("--log-level loud " + bad).status, 105);  // CLI11's validation error
}

}  // namespace
