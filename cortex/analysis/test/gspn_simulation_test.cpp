// Tests for cortex/analysis/src/gspn_simulation.cpp: the simulator's intervals
// cover the exact solutions of the same composed nets (AnalyzeGspn) as often
// as their confidence says.

#include "petrel/cortex/analysis/gspn_simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "petrel/cortex/analysis/gspn_analysis.h"
#include "petrel/cortex/analysis/net_composition.h"
#include "petrel/cortex/pnml.h"

namespace petrel::cortex {
namespace {

const std::string kNets = std::string(PETREL_SOURCE_DIR) + "/cortex/nets/analysis/";

ComposedNet Compose(const std::string& file) {
  return ComposeFiles({kNets + file});
}

bool Covers(const Estimate& e, double exact) {
  return std::abs(e.mean - exact) <= e.half_width;
}

TEST(StudentQuantileTest, MatchesTables) {
  EXPECT_NEAR(StudentQuantile(0.95, 1), 12.7062, 1e-4);
  EXPECT_NEAR(StudentQuantile(0.95, 9), 2.2622, 1e-4);
  EXPECT_NEAR(StudentQuantile(0.99, 30), 2.7500, 1e-4);
  EXPECT_NEAR(StudentQuantile(0.95, 100000), 1.95997, 1e-4);
}

// M/M/1/K (K = 5, arrivals 1, service 1.5): over 200 repetitions the 95 %
// intervals of the long-run queue length (batch means) and of the queue length
// at t = 2 (independent runs) each cover the exact value at least 90 % of the time.
TEST(GspnSimulationTest, IntervalsCoverTheExactMm1kValues) {
  const ComposedNet net = Compose("queues/mm1k.pnml");
  GspnAnalysisRequest exact_request;
  exact_request.steady = true;
  exact_request.times = {2.0};
  exact_request.measures = {"n=tokens(customers)", "full=prob(customers==5)"};
  const GspnAnalysisReport exact = AnalyzeGspn(net, exact_request);
  // p_n = r^n (1 - r) / (1 - r^6) with r = 2/3.
  double mean = 0.0, norm = 0.0;
  for (int n = 0; n <= 5; ++n) {
    mean += n * std::pow(2.0 / 3.0, n);
    norm += std::pow(2.0 / 3.0, n);
  }
  ASSERT_NEAR(exact.steady[0], mean / norm, 1e-10);

  int steady_covered = 0, transient_covered = 0, full_covered = 0;
  const int repetitions = 200;
  for (int rep = 0; rep < repetitions; ++rep) {
    SimulationRequest r;
    r.measures = exact_request.measures;
    r.until = 400.0;
    r.times = {2.0};
    r.steady = true;
    r.runs = 40;
    r.batches = 5;
    r.seed = 1000 + static_cast<std::uint64_t>(rep);
    r.threads = 1;
    const SimulationReport s = SimulateGspn(net, r);
    ASSERT_EQ(s.steady.size(), 2u);
    EXPECT_EQ(s.steady[0].samples, 200);
    steady_covered += Covers(s.steady[0], exact.steady[0]);
    full_covered += Covers(s.steady[1], exact.steady[1]);
    transient_covered += Covers(s.transient[0][0], exact.transient[0].values[0]);
  }
  EXPECT_GE(steady_covered, 180);
  EXPECT_GE(full_covered, 180);
  EXPECT_GE(transient_covered, 180);
}

// Kanban N = 2 (4 600 states): the throughput of the entry transition, long
// run and at t = 5, covered as often.
TEST(GspnSimulationTest, IntervalsCoverTheExactKanbanThroughput) {
  const ComposedNet net = Compose("kanban/kanban-2.pnml");
  GspnAnalysisRequest exact_request;
  exact_request.steady = true;
  exact_request.times = {5.0};
  exact_request.measures = {"in=throughput(in1)", "m1=tokens(m1)"};
  const GspnAnalysisReport exact = AnalyzeGspn(net, exact_request);
  ASSERT_NEAR(exact.steady[0], 0.17387170617784758, 1e-9);
  int covered[3] = {0, 0, 0};
  for (int rep = 0; rep < 200; ++rep) {
    SimulationRequest r;
    r.measures = exact_request.measures;
    r.until = 1000.0;
    r.times = {5.0};
    r.steady = true;
    r.runs = 20;
    r.batches = 4;
    r.seed = 7 + static_cast<std::uint64_t>(rep);
    r.threads = 1;
    const SimulationReport s = SimulateGspn(net, r);
    covered[0] += Covers(s.steady[0], exact.steady[0]);
    covered[1] += Covers(s.steady[1], exact.steady[1]);
    covered[2] += Covers(s.transient[0][0], exact.transient[0].values[0]);
  }
  EXPECT_GE(covered[0], 180);
  EXPECT_GE(covered[1], 180);
  EXPECT_GE(covered[2], 180);
}

// Immediate transitions, their weights and a loop of immediates that can be
// left (the thesis' Figure 3 net): the long run matches the exact solution.
TEST(GspnSimulationTest, ImmediateTransitionsFollowTheirWeights) {
  const ComposedNet net = Compose("queues/switch.pnml");
  GspnAnalysisRequest exact_request;
  exact_request.steady = true;
  exact_request.measures = {"p1=prob(p1)", "tE1=throughput(tE1)"};
  const GspnAnalysisReport exact = AnalyzeGspn(net, exact_request);
  SimulationRequest r;
  r.measures = exact_request.measures;
  r.until = 20000.0;
  r.steady = true;
  r.runs = 4;
  r.seed = 3;
  const SimulationReport s = SimulateGspn(net, r);
  EXPECT_GT(s.immediate_firings, 0u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.steady[i].mean, exact.steady[i], 4 * s.steady[i].half_width) << i;
    EXPECT_LT(s.steady[i].half_width, 0.02);
  }
}

// The answer depends on the seed and the runs, not on the threads.
TEST(GspnSimulationTest, ThreadsDoNotChangeTheAnswer) {
  const ComposedNet net = Compose("kanban/kanban-2.pnml");
  SimulationRequest r;
  r.measures = {"in=throughput(in1)"};
  r.until = 200.0;
  r.times = {1.0, 10.0};
  r.steady = true;
  r.runs = 6;
  r.seed = 11;
  r.threads = 1;
  const SimulationReport one = SimulateGspn(net, r);
  r.threads = 3;
  const SimulationReport three = SimulateGspn(net, r);
  EXPECT_EQ(three.threads, 3);
  EXPECT_EQ(one.events, three.events);
  EXPECT_EQ(one.steady[0].mean, three.steady[0].mean);
  EXPECT_EQ(one.transient[1][0].mean, three.transient[1][0].mean);
  r.seed = 12;
  EXPECT_NE(SimulateGspn(net, r).events, one.events);
}

TEST(GspnSimulationTest, RejectsBadRequests) {
  const ComposedNet net = Compose("queues/mm1k.pnml");
  SimulationRequest good;
  good.measures = {"n=tokens(customers)"};
  good.until = 10.0;
  good.steady = true;
  auto fails = [&](auto change, const std::string& expected) {
    SimulationRequest r = good;
    change(r);
    try {
      SimulateGspn(net, r);
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  fails([](SimulationRequest& r) { r.until = 0.0; }, "until");
  fails([](SimulationRequest& r) { r.measures.clear(); }, "no measure");
  fails([](SimulationRequest& r) { r.times = {11.0}; }, "outside");
  fails([](SimulationRequest& r) { r.runs = 0; }, "runs");
  fails([](SimulationRequest& r) { r.confidence = 1.0; }, "confidence");
  fails([](SimulationRequest& r) { r.warmup = 10.0; }, "warm-up");
  fails([](SimulationRequest& r) { r.steady = false; }, "nothing to estimate");
  fails([](SimulationRequest& r) { r.measures = {"x=tokens(nowhere)"}; }, "nowhere");
  fails(
      [](SimulationRequest& r) {
        r.measures = {"x=throughput(arrive)", "x=tokens(customers)"};
      },
      "twice");
}

// A loop of immediate transitions that cannot be left (the Figure 3 net with
// the way out, tI2, at weight 0) ends the run with an error naming the
// marking, instead of spinning.
TEST(GspnSimulationTest, ReportsALoopOfImmediates) {
  ComposedNet net = Compose("queues/switch.pnml");
  ApplySetting("tI2.weight=0", &net);
  SimulationRequest r;
  r.measures = {"p1=tokens(p1)"};
  r.until = 100.0;
  r.steady = true;
  r.runs = 1;
  r.max_immediate_chain = 1000;
  try {
    SimulateGspn(net, r);
    ADD_FAILURE() << "no error";
  } catch (const GspnError& e) {
    EXPECT_NE(std::string(e.what()).find("loop of immediate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("p3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace petrel::cortex
