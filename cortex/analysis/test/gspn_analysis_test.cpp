// Tests for cortex/analysis/src/gspn_analysis.cpp and cortex/analysis/src/sensitivity.cpp.

#include "petrel/cortex/analysis/gspn_analysis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "petrel/cortex/analysis/sensitivity.h"

namespace petrel::cortex {
namespace {

using testing::HasSubstr;

const std::string kNets = std::string(PETREL_SOURCE_DIR) + "/cortex/nets/analysis/";

TEST(GspnAnalysisTest, SolvesSteadyTransientAndAbsorption) {
  const ComposedNet net = ComposeFiles({kNets + "queues/erlang.pnml"});
  GspnAnalysisRequest request;
  request.steady = true;
  request.absorption = true;
  request.times = {1.0};
  request.measures = {"done=prob(stage4==1)", "first=tokens(stage0)"};
  const GspnAnalysisReport dut = AnalyzeGspn(net, request);
  EXPECT_EQ(dut.tangible_states, 5u);
  EXPECT_EQ(dut.ctmc_edges, 4);
  ASSERT_EQ(dut.steady.size(), 2u);
  EXPECT_NEAR(dut.steady[0], 1.0, 1e-12);
  EXPECT_NEAR(dut.mean_time_to_absorption, 2.0, 1e-12);
  ASSERT_EQ(dut.transient.size(), 1u);
  EXPECT_NEAR(dut.transient[0].values[1], std::exp(-2.0), 1e-10);
  EXPECT_LE(dut.transient_truncation_error, 1e-10);
}

TEST(GspnAnalysisTest, SettingsChangeRatesAndWeights) {
  ComposedNet net = ComposeFiles({kNets + "queues/mmck.pnml"});
  ApplySetting("arrive.rate=4", &net);
  EXPECT_EQ(net.net.transition(net.FindTransition("arrive")).rate.text(), "4");
  ApplySetting("serve.rate=0.5*min(#(customers), 2)", &net);
  EXPECT_EQ(net.net.transition(net.FindTransition("serve")).rate.places().size(), 1u);
  EXPECT_THAT([&] { ApplySetting("arrive.speed=1", &net); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("unknown field 'speed'")));
  EXPECT_THAT([&] { ApplySetting("arrive.weight=1", &net); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("is timed")));
  EXPECT_THAT([&] { ApplySetting("nothing.rate=1", &net); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("no transition named")));
  EXPECT_THAT([&] { ApplySetting("serve.rate=#(nowhere)", &net); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("column")));
  ComposedNet sw = ComposeFiles({kNets + "queues/switch.pnml"});
  ApplySetting("tI3.weight=0", &sw);
  EXPECT_EQ(sw.net.transition(sw.FindTransition("tI3")).weight, 0.0);
}

TEST(GspnAnalysisTest, RejectsDuplicateMeasureNames) {
  const ComposedNet net = ComposeFiles({kNets + "queues/mmck.pnml"});
  EXPECT_THAT(
      [&] {
        ParseMeasures(net, {"a=tokens(customers)", "a=prob(customers)"});
      },
      testing::ThrowsMessage<MeasureError>(HasSubstr("used twice")));
}

TEST(SensitivityTest, FailureLabelsAndGroups) {
  EXPECT_TRUE(IsFailureLabel("f1"));
  EXPECT_TRUE(IsFailureLabel("FailToCatch"));
  EXPECT_FALSE(IsFailureLabel("s7"));
  EXPECT_FALSE(IsFailureLabel("forward"));
  const ComposedNet net = ComposeFiles({kNets + "queues/mmck.pnml"});
  const SensitivityGroup g = ParseSensitivityGroup(net, "service=serve,/arrive");
  ASSERT_EQ(g.transitions.size(), 2u);
  EXPECT_TRUE(g.divide[1]);
  // Faster service, slower arrivals: fewer customers.
  GspnAnalysisRequest request;
  request.measures = {"n=tokens(customers)"};
  request.steady = true;
  const SensitivityResult dut = AnalyzeSensitivity(net, request, {g}, 2.0);
  ASSERT_EQ(dut.rows.size(), 1u);
  EXPECT_LT(dut.rows[0].change, 0.0);
  EXPECT_THROW(AnalyzeSensitivity(net, request, {g}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace petrel::cortex
