// Tests for cortex/analysis/src/gspn_state_space.cpp.

#include "petrel/cortex/analysis/gspn_state_space.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numeric>
#include <string>
#include <vector>

#include "petrel/cortex/pnml.h"

namespace petrel::cortex {
namespace {

using testing::HasSubstr;

const std::string kNets = std::string(PETREL_SOURCE_DIR) + "/cortex/nets/analysis/";

PetriNet Load(const std::string& file) {
  PnmlReadOptions options;
  options.validate = false;
  return ReadPnmlFile(kNets + file, options).net;
}

TransitionId Timed(PetriNet* net, const std::string& name, double rate) {
  Transition t;
  t.name = name;
  t.timed = true;
  t.rate = RateExpression::Constant(rate);
  return net->AddTransition(t);
}

TransitionId Immediate(PetriNet* net, const std::string& name, double weight, int priority = 1) {
  Transition t;
  t.name = name;
  t.weight = weight;
  t.priority = priority;
  return net->AddTransition(t);
}

// Published state counts of the Kanban system (Ciardo and Tilgner; PRISM).
TEST(GspnStateSpaceTest, KanbanStateCounts) {
  const int expected[] = {160, 4600, 58400};
  const long long edges[] = {616, 28120, 446400};
  for (int n = 1; n <= 3; ++n) {
    const GspnStateSpace dut =
        GspnStateSpace::Build(Load("kanban/kanban-" + std::to_string(n) + ".pnml"));
    EXPECT_EQ(dut.num_tangible(), expected[n - 1]) << "N = " << n;
    EXPECT_EQ(dut.num_vanishing(), 0u);
    EXPECT_EQ(dut.ctmc().num_edges(), edges[n - 1]) << "N = " << n;
    EXPECT_DOUBLE_EQ(std::accumulate(dut.ctmc().initial.begin(), dut.ctmc().initial.end(), 0.0),
                     1.0);
    EXPECT_EQ(dut.ctmc().initial[0], 1.0);
  }
}

// An escapable loop of immediates: from v1 = {a} the switch goes to tangible
// A or to v2 = {b}, which goes back to v1 (weight 1) or to tangible B
// (weight 2): P(A) = 0.6, P(B) = 0.4 from v1.
TEST(GspnStateSpaceTest, EliminatesEscapableImmediateLoops) {
  PetriNet net("loop");
  const PlaceId start = net.AddPlace("start", 1);
  const PlaceId a = net.AddPlace("a");
  const PlaceId b = net.AddPlace("b");
  const PlaceId ta = net.AddPlace("A");
  const PlaceId tb = net.AddPlace("B");
  const TransitionId go = Timed(&net, "go", 2.0);
  net.AddArc(start, go);
  net.AddArc(go, a);
  const TransitionId a_to_A = Immediate(&net, "a_to_A", 1.0);
  net.AddArc(a, a_to_A);
  net.AddArc(a_to_A, ta);
  const TransitionId a_to_b = Immediate(&net, "a_to_b", 1.0);
  net.AddArc(a, a_to_b);
  net.AddArc(a_to_b, b);
  const TransitionId b_to_a = Immediate(&net, "b_to_a", 1.0);
  net.AddArc(b, b_to_a);
  net.AddArc(b_to_a, a);
  const TransitionId b_to_B = Immediate(&net, "b_to_B", 2.0);
  net.AddArc(b, b_to_B);
  net.AddArc(b_to_B, tb);

  const GspnStateSpace dut = GspnStateSpace::Build(net);

  ASSERT_EQ(dut.num_tangible(), 3);  // start, A, B
  EXPECT_EQ(dut.num_vanishing(), 2u);
  const auto& rates = dut.ctmc().rates;
  double to_a = 0.0;
  double to_b = 0.0;
  for (int s = 1; s < 3; ++s) {
    (dut.marking(s)[ta] == 1 ? to_a : to_b) = rates.coeff(0, s);
  }
  EXPECT_NEAR(to_a, 2.0 * 0.6, 1e-12);
  EXPECT_NEAR(to_b, 2.0 * 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(dut.ctmc().exit_rates[0], 2.0);
}

TEST(GspnStateSpaceTest, ReportsInescapableImmediateLoopWithItsMarkings) {
  PetriNet net("trap");
  const PlaceId start = net.AddPlace("start", 1);
  const PlaceId ping = net.AddPlace("ping");
  const PlaceId pong = net.AddPlace("pong");
  const TransitionId go = Timed(&net, "go", 1.0);
  net.AddArc(start, go);
  net.AddArc(go, ping);
  const TransitionId t1 = Immediate(&net, "t1", 1.0);
  net.AddArc(ping, t1);
  net.AddArc(t1, pong);
  const TransitionId t2 = Immediate(&net, "t2", 1.0);
  net.AddArc(pong, t2);
  net.AddArc(t2, ping);

  EXPECT_THAT([&] { GspnStateSpace::Build(net); },
              testing::ThrowsMessage<GspnError>(testing::AllOf(
                  HasSubstr("inescapable loop"), HasSubstr("{ping}"), HasSubstr("{pong}"))));
}

// Only the enabled immediates of the highest priority may fire.
TEST(GspnStateSpaceTest, ImmediatePriorityBeatsWeight) {
  PetriNet net("priority");
  const PlaceId start = net.AddPlace("start", 1);
  const PlaceId choice = net.AddPlace("choice");
  const PlaceId high = net.AddPlace("high");
  const PlaceId low = net.AddPlace("low");
  const TransitionId go = Timed(&net, "go", 1.0);
  net.AddArc(start, go);
  net.AddArc(go, choice);
  const TransitionId h = Immediate(&net, "h", 1.0, 2);
  net.AddArc(choice, h);
  net.AddArc(h, high);
  const TransitionId l = Immediate(&net, "l", 100.0, 1);
  net.AddArc(choice, l);
  net.AddArc(l, low);

  const GspnStateSpace dut = GspnStateSpace::Build(net);

  ASSERT_EQ(dut.num_tangible(), 2);
  EXPECT_EQ(dut.marking(1)[high], 1);
}

// The thesis' Figure 3 net: the conflict at p3 between tI2 (back to p1) and
// tI3 (p3 to itself) is an escapable loop; every firing returns to p1.
TEST(GspnStateSpaceTest, ThesisFigure3SwitchReturnsToP1) {
  const PetriNet net = Load("queues/switch.pnml");
  const GspnStateSpace dut = GspnStateSpace::Build(net);
  EXPECT_EQ(dut.num_tangible(), 1);
  EXPECT_EQ(dut.num_vanishing(), 2u);  // {p2} and {p3}
  EXPECT_EQ(dut.ctmc().num_edges(), 0);
  EXPECT_DOUBLE_EQ(dut.TransitionRates(net.GetTransition("tE2"))[0], 3.0);
}

TEST(GspnStateSpaceTest, MarkingDependentAndInfiniteServerRates) {
  const PetriNet mmck = Load("queues/mmck.pnml");
  const GspnStateSpace queue = GspnStateSpace::Build(mmck);
  ASSERT_EQ(queue.num_tangible(), 9);  // 0..8 customers (inhibitor at 8)
  const std::vector<double> serve = queue.TransitionRates(mmck.GetTransition("serve"));
  for (int s = 0; s < 9; ++s) {
    const int n = queue.marking(s)[mmck.GetPlace("customers")];
    EXPECT_DOUBLE_EQ(serve[s], 0.75 * std::min(n, 3));
  }
  const PetriNet mminf = Load("queues/mminf.pnml");
  const GspnStateSpace servers = GspnStateSpace::Build(mminf);
  const std::vector<double> rates = servers.TransitionRates(mminf.GetTransition("serve"));
  for (int s = 0; s < servers.num_tangible(); ++s) {
    EXPECT_DOUBLE_EQ(rates[s], servers.marking(s)[mminf.GetPlace("customers")]);
  }
  EXPECT_THROW(queue.TransitionRates(TransitionId(7)), std::invalid_argument);
}

// Places start with the bits of the largest initial count and widen as needed.
TEST(GspnStateSpaceTest, WidensPackedMarkings) {
  PetriNet net("grow");
  const PlaceId p = net.AddPlace("p", 0);
  const TransitionId add = Timed(&net, "add", 1.0);
  net.AddArc(add, p);
  net.AddInhibitorArc(p, add, 1000);
  const GspnStateSpace dut = GspnStateSpace::Build(net);
  EXPECT_EQ(dut.num_tangible(), 1001);
  int largest = 0;
  for (int s = 0; s < dut.num_tangible(); ++s) largest = std::max(largest, dut.marking(s)[p]);
  EXPECT_EQ(largest, 1000);
}

// A birth-death chain 0..k whose deaths are infinite-server (rate n in state
// n): k + 1 distinct rates, kept in one-byte codes up to 256, in two bytes up
// to 65 536, as values beyond.
TEST(GspnStateSpaceTest, CodesRatesInOneOrTwoBytesOrKeepsThem) {
  for (const int k : {100, 1000, 70000}) {
    PetriNet net("birth-death");
    const PlaceId p = net.AddPlace("p", 0);
    const TransitionId birth = Timed(&net, "birth", 0.5);
    net.AddArc(birth, p);
    net.AddInhibitorArc(p, birth, k);
    Transition death;
    death.name = "death";
    death.timed = true;
    death.infinite_server = true;
    const TransitionId d = net.AddTransition(death);
    net.AddArc(p, d);
    const GspnStateSpace dut = GspnStateSpace::Build(net);
    ASSERT_EQ(dut.num_tangible(), k + 1);
    const RateMatrix& q = dut.ctmc().rates;
    EXPECT_EQ(!q.code8.empty(), k < 256) << k;
    EXPECT_EQ(!q.code16.empty(), k >= 256 && k < 65536) << k;
    EXPECT_EQ(!q.value.empty(), k >= 65536) << k;
    for (int s = 0; s < dut.num_tangible(); ++s) {
      const int n = dut.marking(s)[p];
      for (int e = q.col_starts[s]; e < q.col_starts[s + 1]; ++e) {
        const int from = dut.marking(q.row_index[e])[p];
        ASSERT_EQ(q.rate(e), from < n ? 0.5 : static_cast<double>(from)) << k;
      }
    }
  }
}

TEST(GspnStateSpaceTest, StopsAtMaxStates) {
  PetriNet net("unbounded");
  const PlaceId p = net.AddPlace("p", 0);
  const TransitionId add = Timed(&net, "add", 1.0);
  net.AddArc(add, p);
  StateSpaceOptions options;
  options.max_states = 100;
  EXPECT_THAT([&] { GspnStateSpace::Build(net, options); },
              testing::ThrowsMessage<GspnError>(HasSubstr("more than 100 tangible markings")));
}

TEST(GspnStateSpaceTest, RejectsNegativeRates) {
  PetriNet net("negative");
  const PlaceId p = net.AddPlace("p", 1);
  Transition t;
  t.name = "bad";
  t.timed = true;
  t.rate = RateExpression::Parse("1 - 2*#(p)", [&](std::string_view) { return p; });
  const TransitionId bad = net.AddTransition(t);
  net.AddArc(p, bad);
  EXPECT_THAT([&] { GspnStateSpace::Build(net); },
              testing::ThrowsMessage<GspnError>(
                  testing::AllOf(HasSubstr("[bad]"), HasSubstr("rate -1"), HasSubstr("{p}"))));
}

}  // namespace
}  // namespace petrel::cortex
