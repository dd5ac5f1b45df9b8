// Tests for cortex/analysis/src/transient.cpp.

#include "petrel/cortex/analysis/transient.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "petrel/cortex/analysis/gspn_state_space.h"
#include "petrel/cortex/pnml.h"

namespace petrel::cortex {
namespace {

const std::string kNets = std::string(PETREL_SOURCE_DIR) + "/cortex/nets/analysis/";

PetriNet Load(const std::string& file) {
  PnmlReadOptions options;
  options.validate = false;
  return ReadPnmlFile(kNets + file, options).net;
}

TEST(TransientTest, PoissonWeightsSumToOneWithinTheirBound) {
  for (double lambda : {0.0, 0.3, 5.0, 90.0, 4000.0}) {
    const PoissonWeights dut = ComputePoissonWeights(lambda, 1e-10);
    const double sum = std::accumulate(dut.weights.begin(), dut.weights.end(), 0.0);
    EXPECT_NEAR(sum, 1.0, 1e-13) << lambda;
    EXPECT_LE(dut.tail_bound, 0.5e-10) << lambda;
    EXPECT_EQ(static_cast<int>(dut.weights.size()), dut.right - dut.left + 1);
    // The kept weights are the Poisson probabilities up to the kept mass.
    const int k = dut.left + static_cast<int>(dut.weights.size()) / 2;
    const double exact =
        std::exp(-lambda + k * std::log(std::max(lambda, 1e-300)) - std::lgamma(k + 1.0));
    EXPECT_NEAR(dut.weights[static_cast<std::size_t>(k - dut.left)], exact, 1e-10) << lambda;
  }
  EXPECT_THROW(ComputePoissonWeights(-1.0, 1e-10), std::invalid_argument);
  EXPECT_THROW(ComputePoissonWeights(1.0, 0.0), std::invalid_argument);
}

// M/M/infinity from empty: N(t) ~ Poisson(lambda/mu (1 - exp(-mu t))).
TEST(TransientTest, MatchesInfiniteServerQueue) {
  const PetriNet net = Load("queues/mminf.pnml");
  const GspnStateSpace space = GspnStateSpace::Build(net);
  const PlaceId customers = net.GetPlace("customers");
  const auto n = static_cast<std::size_t>(space.num_tangible());
  std::vector<double> tokens(n);
  std::vector<double> two(n);
  for (int s = 0; s < space.num_tangible(); ++s) {
    tokens[static_cast<std::size_t>(s)] = space.marking(s)[customers];
    two[static_cast<std::size_t>(s)] = space.marking(s)[customers] == 2 ? 1.0 : 0.0;
  }
  TransientOptions options;
  options.epsilon = 1e-12;
  const std::vector<double> times = {0.0, 0.5, 1.0, 3.0, 10.0};
  const TransientResult dut = SolveTransient(space.ctmc(), times, {tokens, two}, options);
  ASSERT_EQ(dut.points.size(), times.size());
  for (const TransientPoint& p : dut.points) {
    const double m = 3.0 * (1.0 - std::exp(-p.time));
    EXPECT_NEAR(p.values[0], m, 1e-9) << p.time;
    EXPECT_NEAR(p.values[1], std::exp(-m) * m * m / 2.0, 1e-11) << p.time;
    EXPECT_LE(p.error_bound, 1e-12);
  }
  EXPECT_DOUBLE_EQ(dut.uniformization_rate, 3.0 + 39.0);  // 39 customers, one arriving
}

// Four stages of rate 2: P(done by t) is the Erlang(4, 2) distribution.
TEST(TransientTest, MatchesErlangDistribution) {
  const PetriNet net = Load("queues/erlang.pnml");
  const GspnStateSpace space = GspnStateSpace::Build(net);
  std::vector<double> done(static_cast<std::size_t>(space.num_tangible()));
  for (int s = 0; s < space.num_tangible(); ++s) {
    done[static_cast<std::size_t>(s)] = space.marking(s)[net.GetPlace("stage4")];
  }
  TransientOptions options;
  options.keep_distributions = true;
  const TransientResult dut = SolveTransient(space.ctmc(), {0.25, 1.0, 4.0}, {done}, options);
  for (const TransientPoint& p : dut.points) {
    const double x = 2.0 * p.time;
    const double cdf = 1.0 - std::exp(-x) * (1.0 + x + x * x / 2.0 + x * x * x / 6.0);
    EXPECT_NEAR(p.values[0], cdf, 1e-10) << p.time;
    EXPECT_EQ(p.distribution.size(), done.size());
    EXPECT_NEAR(std::accumulate(p.distribution.begin(), p.distribution.end(), 0.0), 1.0, 1e-10);
  }
  EXPECT_THROW(SolveTransient(space.ctmc(), {-1.0}, {done}), std::invalid_argument);
  EXPECT_THROW(SolveTransient(space.ctmc(), {1.0}, {{1.0}}), std::invalid_argument);  // too short
}

}  // namespace
}  // namespace petrel::cortex
