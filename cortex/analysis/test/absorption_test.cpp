// Tests for cortex/analysis/src/absorption.cpp.

#include "petrel/cortex/analysis/absorption.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "petrel/cortex/analysis/gspn_state_space.h"
#include "petrel/cortex/pnml.h"

namespace petrel::cortex {
namespace {

TEST(AbsorptionTest, ErlangMeanTime) {
  PnmlReadOptions options;
  options.validate = false;
  const PetriNet net =
      ReadPnmlFile(std::string(PETREL_SOURCE_DIR) + "/cortex/nets/analysis/queues/erlang.pnml",
                   options)
          .net;
  const GspnStateSpace space = GspnStateSpace::Build(net);
  for (SteadyStateMethod method : {SteadyStateMethod::kDirect, SteadyStateMethod::kGaussSeidel}) {
    SteadyStateOptions solver;
    solver.method = method;
    solver.tolerance = 1e-14;
    const AbsorptionResult dut = AnalyzeAbsorption(space.ctmc(), solver);
    EXPECT_TRUE(dut.has_absorbing_states);
    EXPECT_NEAR(dut.probability, 1.0, 1e-14);
    EXPECT_NEAR(dut.mean_time, 4.0 / 2.0, 1e-12);
  }
}

// 0 -> 1 (absorbing) at rate 1, 0 -> 2 at rate 1, and 2 <-> 3 forever:
// absorption has probability 1/2, so its mean time is infinite.
TEST(AbsorptionTest, UncertainAbsorptionHasInfiniteMeanTime) {
  const Ctmc c =
      MakeCtmc(4, {{0, 1, 1.0}, {0, 2, 1.0}, {2, 3, 1.0}, {3, 2, 1.0}}, {1.0, 0.0, 0.0, 0.0});
  const AbsorptionResult dut = AnalyzeAbsorption(c);
  EXPECT_NEAR(dut.probability, 0.5, 1e-14);
  EXPECT_TRUE(std::isinf(dut.mean_time));
}

TEST(AbsorptionTest, IrreducibleChainHasNoAbsorbingState) {
  const Ctmc c = MakeCtmc(2, {{0, 1, 1.0}, {1, 0, 2.0}}, {1.0, 0.0});
  const AbsorptionResult dut = AnalyzeAbsorption(c);
  EXPECT_FALSE(dut.has_absorbing_states);
  EXPECT_TRUE(std::isinf(dut.mean_time));
  EXPECT_NEAR(dut.long_run.probabilities[0], 2.0 / 3.0, 1e-14);
}

}  // namespace
}  // namespace petrel::cortex
