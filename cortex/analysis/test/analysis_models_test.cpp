// Tests for the thesis' analysis models (cortex/nets/analysis/case1, case2),
// solved with cortex/analysis/src/gspn_analysis.cpp: they must reproduce the thesis'
// conclusions (5.2, 5.3).

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "petrel/cortex/analysis/gspn_analysis.h"
#include "petrel/cortex/analysis/net_composition.h"
#include "petrel/cortex/analysis/sensitivity.h"

namespace petrel::cortex {
namespace {

const std::string kNets = std::string(PETREL_SOURCE_DIR) + "/cortex/nets/analysis/";

std::vector<std::string> Files(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kNets + dir)) {
    if (e.path().extension() == ".pnml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<double> Curve(const ComposedNet& net, const std::vector<double>& times,
                          const std::string& measure, double* mean_time = nullptr) {
  GspnAnalysisRequest request;
  request.times = times;
  request.absorption = mean_time != nullptr;
  request.measures = {measure};
  const GspnAnalysisReport r = AnalyzeGspn(net, request);
  if (mean_time) *mean_time = r.mean_time_to_absorption;
  std::vector<double> out;
  for (const auto& row : r.transient) {
    EXPECT_LT(row.error_bound, 1e-9);
    out.push_back(row.values[0]);
  }
  return out;
}

// Case 1: improving InterceptBall (its catching rates s7-s9 by 50 %) raises
// the probability of a goal more than improving Dribble2Goal (the HasBall
// loss rate lowered by a third), and sooner.
TEST(AnalysisModelsTest, Case1InterceptBallMattersMoreThanDribble2Goal) {
  const ComposedNet base = ComposeFiles(Files("case1"));
  ASSERT_EQ(base.instances.size(), 9u);
  ComposedNet intercept = base;
  for (const char* s : {"s7", "s8", "s9"}) {
    ApplySetting(std::string("InterceptBall:") + s + ".rate=0.75", &intercept);
  }
  ComposedNet dribble = base;
  ApplySetting("HasBall:T1.rate=0.2", &dribble);

  const std::vector<double> times = {5, 10, 20, 40, 80, 300};
  double t_base = 0, t_intercept = 0, t_dribble = 0;
  const auto p_base = Curve(base, times, "goal=prob(BallOppGoal)", &t_base);
  const auto p_intercept = Curve(intercept, times, "goal=prob(BallOppGoal)", &t_intercept);
  const auto p_dribble = Curve(dribble, times, "goal=prob(BallOppGoal)", &t_dribble);
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_GT(p_dribble[i], p_base[i]) << times[i];
    EXPECT_GT(p_intercept[i], p_dribble[i]) << times[i];
  }
  // Sooner: the goal is reached faster on average, and the early gain is larger.
  EXPECT_LT(t_intercept, t_dribble);
  EXPECT_LT(t_dribble, t_base);
  EXPECT_GT(p_intercept[1] - p_base[1], 1.5 * (p_dribble[1] - p_base[1]));
  EXPECT_GT(p_base.back(), 0.9);  // with time, the attacker almost always scores
}

// The same ranking from pnet sensitivity's analysis: InterceptBall's success
// rates move P(goal at 20 s) the most among the action models.
TEST(AnalysisModelsTest, Case1SensitivityRanksInterceptBallFirst) {
  const ComposedNet net = ComposeFiles(Files("case1"));
  GspnAnalysisRequest request;
  request.times = {20};
  request.measures = {"goal=prob(BallOppGoal)"};
  const std::vector<SensitivityGroup> groups = ActionModelGroups(net);
  ASSERT_EQ(groups.size(), 4u);  // InterceptBall, Dribble2Goal, Dribble2Score, Kick
  const SensitivityResult dut = AnalyzeSensitivity(net, request, groups, 1.5);
  ASSERT_EQ(dut.rows.size(), 4u);
  EXPECT_EQ(dut.rows.front().group, "InterceptBall");
  EXPECT_GT(dut.rows.front().change, 0.0);
  for (const SensitivityRow& row : dut.rows) EXPECT_GE(row.change, 0.0) << row.group;
}

// Case 2: the short pass (the ball left still for the receiver) succeeds
// with a higher probability than the long pass.
TEST(AnalysisModelsTest, Case2ShortPassBeatsLongPass) {
  std::vector<std::string> files = Files("case2");
  std::vector<std::string> short_files = files;
  short_files.push_back(kNets + "case2/scenarios/short_pass.pnml");
  std::vector<std::string> long_files = files;
  long_files.push_back(kNets + "case2/scenarios/long_pass.pnml");
  const ComposedNet short_pass = ComposeFiles(short_files);
  const ComposedNet long_pass = ComposeFiles(long_files);
  const std::vector<double> times = {10, 20};
  const auto has_short = Curve(short_pass, times, "got=prob(R2HasBall)");
  const auto has_long = Curve(long_pass, times, "got=prob(R2HasBall)");
  const auto done_short = Curve(short_pass, times, "done=tokens(R2Done)");
  const auto done_long = Curve(long_pass, times, "done=tokens(R2Done)");
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_GT(has_short[i], has_long[i]) << times[i];
    EXPECT_GT(done_short[i], done_long[i]) << times[i];
  }
  EXPECT_GT(done_short.back(), 1.5 * done_long.back());
}

}  // namespace
}  // namespace petrel::cortex
