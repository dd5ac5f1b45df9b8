// Tests for cortex/analysis/src/steady_state.cpp.

#include "petrel/cortex/analysis/steady_state.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "petrel/cortex/analysis/ctmc.h"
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

double Throughput(const PetriNet& net, const GspnStateSpace& space, const SteadyStateResult& r,
                  const std::string& t) {
  const std::vector<double> rates = space.TransitionRates(net.GetTransition(t));
  return std::inner_product(r.probabilities.begin(), r.probabilities.end(), rates.begin(), 0.0);
}

double Sum(const std::vector<double>& x) {
  return std::accumulate(x.begin(), x.end(), 0.0);
}

// ||a - b||_inf, or with @p one_norm ||a - b||_1.
double Distance(const std::vector<double>& a, const std::vector<double>& b, bool one_norm = false) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    d = one_norm ? d + std::abs(a[i] - b[i]) : std::max(d, std::abs(a[i] - b[i]));
  }
  return d;
}

// A chain built from (from, to, rate) edges starting in state 0; several edges
// of one pair add up.
Ctmc ChainOf(int n, const std::vector<CtmcEdge>& edges) {
  std::vector<double> initial(static_cast<std::size_t>(n), 0.0);
  initial[0] = 1.0;
  return MakeCtmc(n, edges, std::move(initial));
}

// Over-relaxation makes some probabilities negative in the first sweeps of this
// chain; that must count as a change. (It did not: the first sweep reported no
// change, the divergence guard compared every later sweep with 0 and kAuto fell
// back to Gauss-Seidel although SOR(1.2) converges in 19 sweeps.)
TEST(SteadyStateTest, AutoKeepsSorWhenANegativeSweepIsFollowedByConvergence) {
  const Ctmc chain = ChainOf(4, {{0, 1, 6.578032865198284},
                                 {0, 2, 0.72668382580316759},
                                 {0, 3, 27.441282430862074},
                                 {1, 2, 4.2944228774882909},
                                 {1, 3, 2.0082053142868053},
                                 {3, 1, 0.42810196062440903},
                                 {0, 1, 0.01},
                                 {1, 2, 0.01},
                                 {2, 3, 0.01},
                                 {3, 0, 0.01}});
  SteadyStateOptions automatic;
  automatic.direct_limit = 0;  // iterate even on a small chain
  const SteadyStateResult sor = SolveSteadyState(chain, automatic);
  EXPECT_EQ(sor.method, "sor(1.2)");
  SteadyStateOptions direct;
  direct.method = SteadyStateMethod::kDirect;
  const SteadyStateResult exact = SolveSteadyState(chain, direct);
  EXPECT_LT(Distance(sor.probabilities, exact.probabilities), 1e-9);
}

// SOR(1.2) does not contract on this chain (random rates over four decades): kAuto
// notices, falls back to Gauss-Seidel and still gets the direct solver's answer.
TEST(SteadyStateTest, AutoFallsBackToGaussSeidelWhenSorDoesNotContract) {
  const Ctmc chain = ChainOf(7, {{0, 3, 0.022931365344583034},
                                 {0, 4, 63.22694928153588},
                                 {0, 5, 32.114998755491968},
                                 {1, 0, 87.537122353081116},
                                 {1, 2, 0.011763826880890258},
                                 {1, 4, 0.1861164580014838},
                                 {1, 5, 18.441236274626263},
                                 {2, 0, 0.041741350716976544},
                                 {2, 1, 0.040319883069512251},
                                 {2, 4, 0.028393845029728974},
                                 {2, 5, 0.059004871815989283},
                                 {2, 6, 1.5586941030319859},
                                 {3, 0, 0.055542844145169176},
                                 {3, 2, 0.27628425423704384},
                                 {3, 5, 18.238350237440887},
                                 {4, 2, 13.557811363881706},
                                 {4, 3, 10.696972672151542},
                                 {4, 5, 0.16537035902526939},
                                 {4, 6, 3.1297801119970861},
                                 {5, 0, 0.027360425115118436},
                                 {5, 1, 23.752920017516637},
                                 {5, 4, 45.383331612581927},
                                 {5, 6, 0.19745633747920777},
                                 {6, 0, 3.7525008173116885},
                                 {6, 1, 0.55531043571077554},
                                 {6, 3, 0.022038206618922637},
                                 {0, 1, 0.01},
                                 {1, 2, 0.01},
                                 {2, 3, 0.01},
                                 {3, 4, 0.01},
                                 {4, 5, 0.01},
                                 {5, 6, 0.01},
                                 {6, 0, 0.01}});
  SteadyStateOptions relaxed;
  relaxed.method = SteadyStateMethod::kGaussSeidel;
  relaxed.omega = 1.2;
  relaxed.max_iterations = 2000;
  EXPECT_THROW(SolveSteadyState(chain, relaxed), std::runtime_error);  // SOR alone: no

  SteadyStateOptions automatic;
  automatic.direct_limit = 0;
  std::vector<std::string> notices;
  automatic.notice = [&](const std::string& what) { notices.push_back(what); };
  const SteadyStateResult fallback = SolveSteadyState(chain, automatic);
  EXPECT_EQ(fallback.method, "sor(1.2) > gauss-seidel");
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0].rfind("sor(1.2) ", 0), 0u) << notices[0];
  SteadyStateOptions direct;
  direct.method = SteadyStateMethod::kDirect;
  const SteadyStateResult exact = SolveSteadyState(chain, direct);
  EXPECT_LT(Distance(fallback.probabilities, exact.probabilities), 1e-9);
  EXPECT_LT(fallback.residual, 1e-9);
}

// The polling system of PRISM's examples (polling.py) is stiff: the server
// switches at 200 against service 1 and arrivals 1/N. Whatever kAuto goes
// through, it stops at the residual asked for with the direct solver's answer,
// and it says why it left each method.
TEST(SteadyStateTest, AutoSolvesTheStiffPollingSystem) {
  const PetriNet net = Load("polling/polling-5.pnml");
  const GspnStateSpace space = GspnStateSpace::Build(net);
  ASSERT_EQ(space.num_tangible(), 240);  // 1.5 N 2^N
  SteadyStateOptions direct;
  direct.method = SteadyStateMethod::kDirect;
  const SteadyStateResult exact = SolveSteadyState(space.ctmc(), direct);
  SteadyStateOptions automatic;
  automatic.direct_limit = 0;
  std::vector<std::string> notices;
  automatic.notice = [&](const std::string& what) { notices.push_back(what); };
  const SteadyStateResult dut = SolveSteadyState(space.ctmc(), automatic);
  const double max_exit =
      *std::max_element(space.ctmc().exit_rates.begin(), space.ctmc().exit_rates.end());
  EXPECT_LE(dut.residual, 1e-10 * max_exit);
  EXPECT_LT(Distance(dut.probabilities, exact.probabilities), 1e-8);
  // One notice per method left behind ("a > b > c": two).
  const auto abandoned =
      static_cast<std::size_t>(std::count(dut.method.begin(), dut.method.end(), '>'));
  EXPECT_EQ(notices.size(), abandoned) << dut.method;
}

// Two rings of 100 states (rates 1 both ways round) joined by edges of 1e-6
// and 2e-6: a nearly decomposable chain, on which Gauss-Seidel balances each
// ring in a few sweeps but moves mass between them at the coupling's pace.
Ctmc TwoWeaklyCoupledRings() {
  std::vector<CtmcEdge> edges;
  for (int ring = 0; ring < 2; ++ring) {
    for (int k = 0; k < 100; ++k) {
      const int a = 100 * ring + k, b = 100 * ring + (k + 1) % 100;
      edges.push_back({a, b, 1.0});
      edges.push_back({b, a, 1.0 + 0.01 * k});
    }
  }
  edges.push_back({0, 100, 1e-6});
  edges.push_back({150, 50, 2e-6});
  return ChainOf(200, edges);
}

// Every fallback of kAuto down to BiCGSTAB: on the coupled rings neither SOR
// nor Gauss-Seidel halves its residual in 50 sweeps; the Krylov method, then
// Gauss-Seidel from its vector, reaches the direct solver's answer (without
// BiCGSTAB, Gauss-Seidel alone does not converge in 400 sweeps, below).
TEST(SteadyStateTest, AutoReachesBicgstabWhenGaussSeidelStalls) {
  const Ctmc chain = TwoWeaklyCoupledRings();
  SteadyStateOptions direct;
  direct.method = SteadyStateMethod::kDirect;
  const SteadyStateResult exact = SolveSteadyState(chain, direct);
  SteadyStateOptions automatic;
  automatic.direct_limit = 0;
  std::vector<std::string> notices;
  automatic.notice = [&](const std::string& what) { notices.push_back(what); };
  const SteadyStateResult dut = SolveSteadyState(chain, automatic);
  EXPECT_EQ(dut.method, "sor(1.2) > gauss-seidel > bicgstab > gauss-seidel");
  EXPECT_LE(dut.residual, 1e-10 * 2.0);
  // The coupling makes the chain ill-conditioned (about 1e6): a residual of
  // 1e-14 leaves an error of some 1e-8, the direct solver's as well as ours.
  EXPECT_LT(Distance(dut.probabilities, exact.probabilities), 1e-6);
  EXPECT_LT(dut.iterations, 2000);
  ASSERT_GE(notices.size(), 2u);
  EXPECT_NE(notices[1].find("gauss-seidel stalls"), std::string::npos) << notices[1];
}

// An explicit method is not replaced: when it stalls it goes on, says so
// once, and fails when its sweeps run out.
TEST(SteadyStateTest, ExplicitMethodSaysOnceThatItStalls) {
  SteadyStateOptions gs;
  gs.method = SteadyStateMethod::kGaussSeidel;
  gs.max_iterations = 400;
  std::vector<std::string> notices;
  gs.notice = [&](const std::string& what) { notices.push_back(what); };
  EXPECT_THROW(SolveSteadyState(TwoWeaklyCoupledRings(), gs), std::runtime_error);
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find("gauss-seidel stalls"), std::string::npos) << notices[0];
}

// The published throughput of the Kanban entry transition for N = 1.
TEST(SteadyStateTest, KanbanThroughputMatchesPublishedValue) {
  const PetriNet net = Load("kanban/kanban-1.pnml");
  const GspnStateSpace space = GspnStateSpace::Build(net);
  for (SteadyStateMethod method : {SteadyStateMethod::kDirect, SteadyStateMethod::kGaussSeidel}) {
    SteadyStateOptions options;
    options.method = method;
    options.tolerance = 1e-13;
    const SteadyStateResult dut = SolveSteadyState(space.ctmc(), options);
    EXPECT_TRUE(dut.irreducible);
    EXPECT_NEAR(Throughput(net, space, dut, "in1"), 0.0925846346333826, 1e-12);
    EXPECT_LT(dut.residual, 1e-13);
    EXPECT_NEAR(Sum(dut.probabilities), 1.0, 1e-14);
  }
}

// Gauss-Seidel, SOR and the direct solver agree on Kanban N = 2 and 3; in
// steady state every cell passes parts at the entry throughput.
TEST(SteadyStateTest, IterativeAndDirectAgreeOnKanban) {
  for (int n = 2; n <= 3; ++n) {
    const PetriNet net = Load("kanban/kanban-" + std::to_string(n) + ".pnml");
    const GspnStateSpace space = GspnStateSpace::Build(net);
    SteadyStateOptions gs;
    gs.method = SteadyStateMethod::kGaussSeidel;
    gs.tolerance = 1e-12;
    const SteadyStateResult iterative = SolveSteadyState(space.ctmc(), gs);
    EXPECT_EQ(iterative.method, "gauss-seidel");
    EXPECT_GT(iterative.iterations, 0);
    SteadyStateOptions sor = gs;
    sor.omega = 1.2;
    const SteadyStateResult relaxed = SolveSteadyState(space.ctmc(), sor);
    EXPECT_EQ(relaxed.method, "sor(1.2)");
    SteadyStateOptions automatic;
    automatic.tolerance = 1e-12;
    const SteadyStateResult chosen = SolveSteadyState(space.ctmc(), automatic);
    EXPECT_EQ(chosen.method, "sor(1.2)");  // above direct_limit
    const double in = Throughput(net, space, iterative, "in1");
    EXPECT_NEAR(Throughput(net, space, chosen, "in1"), in, 1e-10);
    EXPECT_NEAR(Throughput(net, space, relaxed, "in1"), in, 1e-10);
    EXPECT_NEAR(Throughput(net, space, iterative, "exit4"), in, 1e-10);
    EXPECT_NEAR(Throughput(net, space, iterative, "synch1_23"), in, 1e-10);
    if (n == 2) {
      SteadyStateOptions direct;
      direct.method = SteadyStateMethod::kDirect;
      const SteadyStateResult exact = SolveSteadyState(space.ctmc(), direct);
      EXPECT_LT(Distance(exact.probabilities, iterative.probabilities, true), 1e-9);
      EXPECT_NEAR(in, 0.17387170617784758, 1e-10);
    }
  }
}

// The polling system's places follow PRISM's variables, and its fast switches
// lead forward in the marking order: SweepOrder() proposes that order, and
// the sweeps in it (on a renumbered copy) give the direct solver's answer in
// the chain's own numbering, in fewer sweeps than the explored order. Kanban's
// explored order is better than its marking order: none is proposed.
TEST(SteadyStateTest, SweepsInTheMarkingOrderWhereItLeadsForward) {
  const PetriNet net = Load("polling/polling-10.pnml");
  const GspnStateSpace space = GspnStateSpace::Build(net);
  const std::vector<int> order = space.SweepOrder();
  ASSERT_EQ(order.size(), static_cast<std::size_t>(space.num_tangible()));
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int s = 0; s < space.num_tangible(); ++s) ASSERT_EQ(sorted[s], s);
  // First the markings with the server polling station 1 (place 0 marked).
  EXPECT_EQ(space.marking(order.front())[PlaceId(0)], 1);
  EXPECT_EQ(space.marking(order.back())[PlaceId(0)], 0);

  SteadyStateOptions direct;
  direct.method = SteadyStateMethod::kDirect;
  const SteadyStateResult exact = SolveSteadyState(space.ctmc(), direct);
  SteadyStateOptions explored;
  explored.direct_limit = 0;
  const SteadyStateResult plain = SolveSteadyState(space.ctmc(), explored);
  SteadyStateOptions ordered = explored;
  ordered.order = order;
  const SteadyStateResult dut = SolveSteadyState(space.ctmc(), ordered);
  EXPECT_EQ(dut.method, "gauss-seidel");  // nearly forward: no over-relaxation
  EXPECT_LT(dut.iterations, plain.iterations / 2);
  EXPECT_LT(Distance(dut.probabilities, exact.probabilities), 1e-9);
  EXPECT_NEAR(Sum(dut.probabilities), 1.0, 1e-12);

  const GspnStateSpace kanban = GspnStateSpace::Build(Load("kanban/kanban-2.pnml"));
  EXPECT_TRUE(kanban.SweepOrder().empty());
}

TEST(SteadyStateTest, RejectsAnOrderThatIsNotAPermutation) {
  const Ctmc c = ChainOf(3, {{0, 1, 1.0}, {1, 2, 1.0}, {2, 0, 1.0}});
  SteadyStateOptions options;
  for (const std::vector<int>& order :
       {std::vector<int>{0, 1}, std::vector<int>{0, 1, 1}, std::vector<int>{0, 1, 3}}) {
    options.order = order;
    EXPECT_THROW(SolveSteadyState(c, options), std::invalid_argument);
  }
  options.order = {2, 0, 1};  // the direct solver ignores it
  EXPECT_NEAR(SolveSteadyState(c, options).probabilities[1], 1.0 / 3.0, 1e-14);
}

// Two blocks swept on two threads, Jacobi between them: the same answer as the
// direct solver on Kanban N = 2, and on the stiff coupled rings kAuto still
// reaches it through its fallbacks.
TEST(SteadyStateTest, BlockSweepsOnTwoThreadsGetTheDirectAnswer) {
  SteadyStateOptions direct;
  direct.method = SteadyStateMethod::kDirect;
  SteadyStateOptions blocks;
  blocks.direct_limit = 0;
  blocks.threads = 2;
  blocks.parallel_states = 0;
  const PetriNet net = Load("kanban/kanban-2.pnml");
  const GspnStateSpace space = GspnStateSpace::Build(net);
  const SteadyStateResult exact = SolveSteadyState(space.ctmc(), direct);
  const SteadyStateResult dut = SolveSteadyState(space.ctmc(), blocks);
  EXPECT_EQ(dut.method, "sor(1.2)");
  EXPECT_LT(Distance(exact.probabilities, dut.probabilities, true), 1e-9);
  EXPECT_NEAR(Throughput(net, space, dut, "in1"), 0.17387170617784758, 1e-10);
  EXPECT_NEAR(Throughput(net, space, dut, "exit4"), Throughput(net, space, dut, "in1"), 1e-10);

  const Ctmc rings = TwoWeaklyCoupledRings();
  const SteadyStateResult stiff = SolveSteadyState(rings, blocks);
  EXPECT_LE(stiff.residual, 1e-10 * 2.0);
  EXPECT_LT(Distance(stiff.probabilities, SolveSteadyState(rings, direct).probabilities), 1e-6);
}

// M/M/c/K: p_n = p_0 (l/m)^n / n! for n <= c, p_0 (l/m)^n / (c! c^(n-c)) above.
TEST(SteadyStateTest, MatchesMmckClosedForm) {
  const PetriNet net = Load("queues/mmck.pnml");
  const GspnStateSpace space = GspnStateSpace::Build(net);
  const SteadyStateResult dut = SolveSteadyState(space.ctmc());
  const double lambda = 2.0, mu = 0.75;
  const int c = 3, k = 8;
  std::vector<double> p(k + 1);
  double sum = 0.0;
  for (int n = 0; n <= k; ++n) {
    const double a = std::pow(lambda / mu, n);
    p[n] = n <= c ? a / std::tgamma(n + 1) : a / (std::tgamma(c + 1) * std::pow(c, n - c));
    sum += p[n];
  }
  const PlaceId customers = net.GetPlace("customers");
  for (int s = 0; s < space.num_tangible(); ++s) {
    EXPECT_NEAR(dut.probabilities[s], p[space.marking(s)[customers]] / sum, 1e-14);
  }
  // Throughput = lambda (1 - p_K) = sum_n p_n mu min(n, c).
  EXPECT_NEAR(Throughput(net, space, dut, "arrive"), lambda * (1 - p[k] / sum), 1e-13);
  EXPECT_NEAR(Throughput(net, space, dut, "serve"), lambda * (1 - p[k] / sum), 1e-13);
}

// A reducible chain: from 0, rate 1 to the absorbing state 1 and rate 3 to
// the closed class {2, 3} (2 -> 3 at rate 1, 3 -> 2 at rate 2).
TEST(SteadyStateTest, MixesBottomComponentsByReachProbability) {
  const Ctmc c = ChainOf(4, {{0, 1, 1.0}, {0, 2, 3.0}, {2, 3, 1.0}, {3, 2, 2.0}});
  EXPECT_EQ(c.exit_rates, (std::vector<double>{4.0, 0.0, 1.0, 2.0}));
  const SteadyStateResult dut = SolveSteadyState(c);
  EXPECT_FALSE(dut.irreducible);
  EXPECT_EQ(dut.bottom_components, 2);
  EXPECT_NEAR(dut.probabilities[0], 0.0, 1e-15);
  EXPECT_NEAR(dut.probabilities[1], 0.25, 1e-14);
  EXPECT_NEAR(dut.probabilities[2], 0.75 * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(dut.probabilities[3], 0.75 / 3.0, 1e-12);
  EXPECT_NEAR(dut.absorption_probability, 0.25, 1e-14);
  EXPECT_NEAR(dut.sojourn[0], 0.25, 1e-14);

  // Swept in another order (the initial state last), iteratively: the same
  // answer, in the chain's own numbering.
  SteadyStateOptions ordered;
  ordered.direct_limit = 0;
  ordered.order = {3, 2, 1, 0};
  const SteadyStateResult swept = SolveSteadyState(c, ordered);
  EXPECT_EQ(swept.bottom_components, 2);
  EXPECT_NEAR(swept.probabilities[1], 0.25, 1e-9);
  EXPECT_NEAR(swept.probabilities[2], 0.75 * 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(swept.probabilities[3], 0.75 / 3.0, 1e-9);
  EXPECT_NEAR(swept.sojourn[0], 0.25, 1e-9);
}

TEST(SteadyStateTest, RejectsBadOmega) {
  const Ctmc c = ChainOf(1, {});
  SteadyStateOptions options;
  options.omega = 2.5;
  EXPECT_THROW(SolveSteadyState(c, options), std::invalid_argument);
}

TEST(SteadyStateTest, RejectsInconsistentChains) {
  Ctmc c = ChainOf(2, {{0, 1, 1.0}, {1, 0, 1.0}});
  c.initial.push_back(0.0);  // three initial probabilities for two states
  EXPECT_THROW(SolveSteadyState(c), std::invalid_argument);
  EXPECT_THROW(SolveSteadyState(Ctmc{}), std::invalid_argument);  // no states
}

// MakeCtmc() stores the chain by column, rows increasing, repeated pairs merged.
TEST(CtmcTest, MakeCtmcBuildsCompressedColumns) {
  const Ctmc c = ChainOf(3, {{2, 0, 1.5}, {1, 0, 0.5}, {0, 2, 2.0}, {1, 0, 0.25}});
  EXPECT_EQ(c.num_states(), 3);
  EXPECT_EQ(c.num_edges(), 3);
  EXPECT_EQ(c.rates.col_starts, (std::vector<int>{0, 2, 2, 3}));
  EXPECT_EQ(c.rates.row_index, (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(c.rates.value, (std::vector<double>{0.75, 1.5, 2.0}));
  EXPECT_EQ(c.exit_rates, (std::vector<double>{2.0, 0.75, 1.5}));
  EXPECT_DOUBLE_EQ(c.rates.coeff(1, 0), 0.75);
  EXPECT_DOUBLE_EQ(c.rates.coeff(0, 1), 0.0);
  // Nothing enters state 1; pi = (3, 0, 4) / 7 balances every state.
  EXPECT_NEAR(GeneratorResidual(c, {3.0 / 7, 0.0, 4.0 / 7}), 0.0, 1e-15);
  EXPECT_NEAR(GeneratorResidual(c, {1.0, 0.0, 0.0}), 2.0, 1e-15);
  EXPECT_THROW(GeneratorResidual(c, {1.0}), std::invalid_argument);
  EXPECT_THROW(MakeCtmc(2, {{0, 2, 1.0}}, {1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(MakeCtmc(2, {{1, 1, 1.0}}, {1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(MakeCtmc(2, {{0, 1, -1.0}}, {1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(MakeCtmc(2, {{0, 1, 1.0}}, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace petrel::cortex
