// Tests for cortex/analysis/src/net_composition.cpp.

#include "petrel/cortex/analysis/net_composition.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/cortex/pnml.h"

namespace petrel::cortex {
namespace {

using testing::HasSubstr;

// Adds a transition that reads @p reads, moves @p from to @p to.
TransitionId Add(PetriNet* net, const std::string& name, bool timed, std::vector<PlaceId> reads,
                 std::vector<PlaceId> from, std::vector<PlaceId> to) {
  Transition t;
  t.name = name;
  t.timed = timed;
  const TransitionId id = net->AddTransition(t);
  for (PlaceId p : reads) {
    net->AddArc(p, id);
    net->AddArc(id, p);
  }
  for (PlaceId p : from) net->AddArc(p, id);
  for (PlaceId p : to) net->AddArc(id, p);
  return id;
}

// behaviour: action.Go (marked) -> action.Done when predicate.Arrived.
NetSource Behaviour(const std::string& file, int go_places = 1) {
  PetriNet net("behaviour");
  const PlaceId done = net.AddPlace("action.Done");
  const PlaceId arrived = net.AddPlace("predicate.Arrived");
  net.AddPlace("predicate.NOT_Arrived");
  for (int k = 0; k < go_places; ++k) {
    Place go;
    go.id = "go" + std::to_string(k);
    go.name = "action.Go";
    go.initial_tokens = k == 0 ? 1 : 0;
    const PlaceId g = net.AddPlace(go);
    Add(&net, "T" + std::to_string(k), false, {arrived}, {g}, {done});
  }
  return {file, net};
}

// action model of Go: NOT_Arrived -> Arrived while action.Go is marked.
NetSource GoModel() {
  PetriNet net("go");
  const PlaceId run = net.AddPlace("action.Go");
  const PlaceId arrived = net.AddPlace("predicate.Arrived");
  const PlaceId not_arrived = net.AddPlace("predicate.NOT_Arrived", 1);
  Add(&net, "s1", true, {run}, {not_arrived}, {arrived});
  return {"models/Go.pnml", net};
}

TEST(NetCompositionTest, MergesPredicatesAndBindsActionModels) {
  const ComposedNet dut = ComposeNets({Behaviour("nets/behaviour.pnml"), GoModel()});
  ASSERT_EQ(dut.instances.size(), 2u);
  EXPECT_EQ(dut.instances[1].name, "Go");
  EXPECT_EQ(dut.instances[1].action, "Go");
  // One Arrived pair, the behaviour's action.Go as the model's running condition.
  EXPECT_EQ(dut.net.num_places(), 4);
  EXPECT_EQ(dut.net.num_transitions(), 2);
  const PlaceId go = dut.FindPlace("behaviour:action.Go");
  EXPECT_EQ(dut.instances[1].bound_to, go);
  EXPECT_EQ(dut.instances[1].places[0], go);
  EXPECT_EQ(dut.FindPlace("Arrived"), dut.FindPlace("predicate.Arrived"));
  EXPECT_EQ(dut.QualifiedName(dut.FindTransition("s1")), "Go:s1");
  // The pair starts false (no file marks predicate.Arrived).
  EXPECT_EQ(dut.net.place(dut.FindPlace("predicate.NOT_Arrived")).initial_tokens, 1);
  EXPECT_EQ(dut.net.place(dut.FindPlace("predicate.Arrived")).initial_tokens, 0);
}

// A coordinator of the new convention (behavior.Go) binds a model whose
// running condition is the old convention's action.Go, and the reverse: the
// composition reads role. and behavior. as action. when it binds.
TEST(NetCompositionTest, BindsModelsAcrossTheLevelPrefixes) {
  NetSource coordinator = Behaviour("nets/role.pnml");
  coordinator.net.RenamePlace(coordinator.net.GetPlace("go0"), "behavior.Go");
  const ComposedNet dut = ComposeNets({coordinator, GoModel()});
  ASSERT_EQ(dut.instances.size(), 2u);
  EXPECT_EQ(dut.instances[1].bound_to, dut.FindPlace("role:behavior.Go"));
  EXPECT_EQ(dut.FindPlace("Go"), dut.FindPlace("role:behavior.Go"));
  NetSource model = GoModel();
  model.net.RenamePlace(model.net.GetPlace("action.Go"), "behavior.Go");
  const ComposedNet reverse = ComposeNets({Behaviour("nets/b.pnml"), model});
  EXPECT_EQ(reverse.instances[1].bound_to, reverse.FindPlace("b:action.Go"));
}

TEST(NetCompositionTest, ReplicatesActionModelPerActionPlace) {
  const ComposedNet dut = ComposeNets({Behaviour("behaviour.pnml", 2), GoModel()});
  ASSERT_EQ(dut.instances.size(), 3u);
  EXPECT_EQ(dut.instances[1].name, "Go@behaviour.go0");
  EXPECT_EQ(dut.instances[2].name, "Go@behaviour.go1");
  EXPECT_NE(dut.instances[1].bound_to, dut.instances[2].bound_to);
  EXPECT_THAT([&] { dut.FindTransition("s1"); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("ambiguous")));
  EXPECT_THAT([&] { dut.FindPlace("action.Go"); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("behaviour:action.Go")));
}

TEST(NetCompositionTest, StandaloneActionModelKeepsItsPlace) {
  const ComposedNet dut = ComposeNets({GoModel()});
  EXPECT_FALSE(dut.instances[0].bound_to.is_valid());
  EXPECT_EQ(dut.net.num_places(), 3);
}

TEST(NetCompositionTest, AnyFileMarkingAPredicateMakesItTrue) {
  PetriNet scenario("scenario");
  scenario.AddPlace("predicate.Arrived", 1);
  const ComposedNet dut = ComposeNets({Behaviour("b.pnml"), GoModel(), {"s.pnml", scenario}});
  EXPECT_EQ(dut.net.place(dut.FindPlace("predicate.Arrived")).initial_tokens, 1);
  EXPECT_EQ(dut.net.place(dut.FindPlace("predicate.NOT_Arrived")).initial_tokens, 0);
}

TEST(NetCompositionTest, RejectsBadInputs) {
  PetriNet both("both");
  both.AddPlace("predicate.X", 1);
  both.AddPlace("predicate.NOT_X", 1);
  EXPECT_THAT(
      [&] {
        ComposeNets({{"both.pnml", both}});
      },
      testing::ThrowsMessage<std::invalid_argument>(HasSubstr("both.pnml: both")));
  PetriNet two("two");
  const PlaceId a = two.AddPlace("action.A");
  const PlaceId b = two.AddPlace("action.B");
  Add(&two, "t", true, {a, b}, {}, {});
  EXPECT_THAT(
      [&] {
        ComposeNets({{"two.pnml", two}});
      },
      testing::ThrowsMessage<std::invalid_argument>(HasSubstr("several action places")));
  EXPECT_THROW(ComposeNets({}), std::invalid_argument);
  EXPECT_THAT([&] { ComposeNets({GoModel()}).FindPlace("nowhere"); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("no place named 'nowhere'")));
}

// Rates are parsed again in the composed net, against their own file's names.
TEST(NetCompositionTest, ReparsesRatesAndSetsThem) {
  PetriNet queue("queue");
  const PlaceId jobs = queue.AddPlace("jobs", 2);
  Transition serve;
  serve.name = "serve";
  serve.timed = true;
  serve.rate = RateExpression::Parse("0.5*#(jobs)", [&](std::string_view) { return jobs; });
  const TransitionId s = queue.AddTransition(serve);
  queue.AddArc(jobs, s);
  ComposedNet dut = ComposeNets({{"a.pnml", queue}, {"b.pnml", queue}});
  const TransitionId b_serve = dut.FindTransition("b:serve");
  ASSERT_EQ(dut.net.transition(b_serve).rate.places().size(), 1u);
  EXPECT_EQ(dut.net.transition(b_serve).rate.places()[0], dut.FindPlace("b:jobs"));
  dut.SetRate(b_serve, dut.ParseRate(b_serve, "3*#(jobs)"));
  EXPECT_EQ(dut.net.transition(b_serve).rate.text(), "3*#(jobs)");
  EXPECT_EQ(dut.net.transition(b_serve).rate.places()[0], dut.FindPlace("b:jobs"));
}

}  // namespace
}  // namespace petrel::cortex
