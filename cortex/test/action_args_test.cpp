// Tests for cortex/src/action_args.cpp and the argument checks of the
// registry, the loader and the executor.
#include "petrel/cortex/action_args.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/cortex/action_registry.h"
#include "petrel/cortex/hierarchy.h"
#include "petrel/cortex/hierarchy_executor.h"
#include "petrel/cortex/label.h"
#include "test_nets.h"

namespace petrel::cortex {
namespace {

using testing::ContainsRegex;
using testing::ElementsAre;
using testing::HasSubstr;
using testing::Pair;
using testing::ThrowsMessage;
using testing_nets::AddNet;

const ArgList kKickArgs = {InputArg<double>("strength", 1.0, "of the full impulse"),
                           InputArg<bool>("lob", false), InputArg<std::string>("aim", "goal"),
                           RequiredArg<double>("distance", "to the target [m]")};

TEST(ActionArgsTest, ParsesEveryKindOfValue) {
  const auto dut = ParseArgList(" strength=0.5, lob = true,aim=partner , note=\"a b\", n=-3e-1 ");
  ASSERT_EQ(dut.size(), 5u);
  EXPECT_THAT(dut[0], Pair("strength", ArgValue(0.5)));
  EXPECT_THAT(dut[1], Pair("lob", ArgValue(true)));
  EXPECT_THAT(dut[2], Pair("aim", ArgValue(std::string("partner"))));
  EXPECT_THAT(dut[3], Pair("note", ArgValue(std::string("a b"))));
  EXPECT_THAT(dut[4], Pair("n", ArgValue(-0.3)));
  EXPECT_TRUE(ParseArgList("").empty());
  EXPECT_TRUE(ParseArgList("   ").empty());
}

TEST(ActionArgsTest, SyntaxErrorsNameTheColumnAndWhatWasExpected) {
  auto column_of = [](const char* text) {
    try {
      (void)ParseArgList(text);
    } catch (const ArgSyntaxError& e) {
      return e.column();
    }
    return 0;
  };
  EXPECT_EQ(column_of("strength"), 9);  // no '='
  EXPECT_EQ(column_of("x=1,,y=2"), 5);  // no name
  EXPECT_EQ(column_of("x=1 y=2"), 5);   // no comma
  EXPECT_EQ(column_of("x=1.2.3"), 3);   // not a number
  EXPECT_EQ(column_of("x=\"open"), 3);  // unterminated string
  EXPECT_EQ(column_of("x=1, x=2"), 6);  // twice
  EXPECT_EQ(column_of("x=1e999"), 3);   // not finite
  EXPECT_THAT([] { (void)ParseArgList("x=1 y=2"); },
              ThrowsMessage<ArgSyntaxError>(HasSubstr("expected ',' or the end")));
  EXPECT_THAT([] { (void)ParseArgList("1x=2"); },
              ThrowsMessage<ArgSyntaxError>(HasSubstr("a name of letters, digits and _")));
}

TEST(ActionArgsTest, BindsDefaultsAndRefusesWhatDoesNotFit) {
  const ActionArgs dut = BindArgs(kKickArgs, {{"distance", 3.0}, {"lob", true}});
  EXPECT_EQ(dut.Number("strength"), 1.0);
  EXPECT_TRUE(dut.Bool("lob"));
  EXPECT_EQ(dut.String("aim"), "goal");
  EXPECT_EQ(dut.Number("distance"), 3.0);
  EXPECT_EQ(dut.ToString(), "aim=goal, distance=3, lob=true, strength=1");
  EXPECT_THAT([&] { (void)dut.Number("aim"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("is a string, not a number")));
  EXPECT_THAT([&] { (void)dut.Number("nothing"); },
              ThrowsMessage<std::out_of_range>(HasSubstr("nothing")));

  EXPECT_THAT([] { (void)BindArgs(kKickArgs, {}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "argument [distance] (number: to the target [m]) is required and missing")));
  EXPECT_THAT(
      [] {
        (void)BindArgs(kKickArgs, {{"distance", 1.0}, {"power", 2.0}});
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("no argument [power] (it takes strength (number, default 1), lob "
                    "(bool, default false), aim (string, default goal), distance "
                    "(number))")));
  EXPECT_THAT(
      [] {
        (void)BindArgs(kKickArgs, {{"distance", std::string("far")}});
      },
      ThrowsMessage<std::invalid_argument>(
          HasSubstr("argument [distance] is a number, got the string far")));
}

TEST(ActionArgsTest, PlaceLabelsCarryArguments) {
  const LabelClass<PlaceKind> kick = ClassifyPlaceLabel("action.Kick#2(strength=0.5)");
  EXPECT_EQ(kick.kind, PlaceKind::kAction);
  EXPECT_EQ(kick.base_name, "Kick");
  EXPECT_EQ(kick.arguments, "strength=0.5");
  EXPECT_TRUE(kick.error.empty());
  EXPECT_EQ(ClassifyPlaceLabel("action.Stop()").arguments, "");
  EXPECT_THAT(ClassifyPlaceLabel("action.Kick(strength=)").error,
              HasSubstr("bad arguments in place label 'action.Kick(strength=)': column 10"));
  EXPECT_THAT(ClassifyPlaceLabel("action.Kick(strength=1").error, HasSubstr("closing ')'"));
  EXPECT_THAT(ClassifyPlaceLabel("macro.TakeFoul(x=1)").error, HasSubstr("has arguments"));
}

class Recorder final : public PrimitiveAction {
 public:
  explicit Recorder(const ActionArgs& args, std::vector<std::string>* log)
      : args_(args), log_(log) {}
  void Start(ActionContext&) override { log_->push_back(args_.ToString()); }
  void Step(ActionContext&) override {}
  void Stop(ActionContext&) override {}

 private:
  ActionArgs args_;
  std::vector<std::string>* log_;
};

InMemoryNetLibrary KickNets(const std::string& behavior) {
  InMemoryNetLibrary library;
  AddNet(&library, "TacticBase", "marking: action.RoleAttacker");
  AddNet(&library, "RoleAttacker", "marking: action.BehaviorKick");
  AddNet(&library, "BehaviorKick", behavior);
  return library;
}

TEST(ActionArgsTest, TheLoaderChecksEveryPlaceAgainstTheManifest) {
  std::vector<std::string> log;
  ActionRegistry actions;
  actions.Register(ActionManifest{"Kick", "kicks", {}, kKickArgs},
                   [&](const ActionArgs& a) { return std::make_unique<Recorder>(a, &log); });
  const PredicateRegistry predicates;
  {
    const InMemoryNetLibrary library =
        KickNets("marking: action.Kick#1(distance=2) action.Kick#2(distance=4,aim=partner)");
    const Hierarchy h = HierarchyLoader(library, &predicates, &actions).Load("TacticBase");
    HierarchyExecutor dut(h, predicates, actions);
    dut.Tick(Duration(0));
    EXPECT_THAT(log, ElementsAre("aim=goal, distance=2, lob=false, strength=1",
                                 "aim=partner, distance=4, lob=false, strength=1"));
  }
  // Every problem at once, with file, line and place.
  const InMemoryNetLibrary bad = KickNets(
      "marking: action.Kick#1 action.Kick#2(distance=1,power=3) action.Kick#3(distance=near)");
  EXPECT_THAT(
      [&] { (void)HierarchyLoader(bad, &predicates, &actions).Load("TacticBase"); },
      ThrowsMessage<LoadError>(AllOf(
          ContainsRegex("BehaviorKick.pnml:[0-9]+: error: place [^ ]+ 'action.Kick#1': action "
                        "\\[Kick\\]: argument \\[distance\\] .* is required and missing"),
          HasSubstr("no argument [power]"),
          HasSubstr("argument [distance] is a number, got the "
                    "string near"),
          HasSubstr("(expected the arguments [Kick] takes: strength (number, default 1)"))));
  // Arguments on a place that runs a net.
  InMemoryNetLibrary on_net;
  AddNet(&on_net, "TacticBase", "marking: action.RoleAttacker(x=1)");
  AddNet(&on_net, "RoleAttacker", "marking: action.BehaviorKick");
  AddNet(&on_net, "BehaviorKick", "marking: action.Kick(distance=1)");
  EXPECT_THAT(
      [&] { (void)HierarchyLoader(on_net, &predicates, &actions).Load("TacticBase"); },
      ThrowsMessage<LoadError>(HasSubstr("runs the net [RoleAttacker] and gives it arguments")));
}

TEST(ActionArgsTest, TheRegistryChecksArgumentsWhenCreating) {
  ActionRegistry dut;
  std::vector<std::string> log;
  dut.Register(ActionManifest{"Kick", "kicks", {}, kKickArgs},
               [&](const ActionArgs& a) { return std::make_unique<Recorder>(a, &log); });
  EXPECT_NE(dut.Create("Kick", {{"distance", 1.0}}), nullptr);
  EXPECT_THAT(
      [&] { (void)dut.Create("Kick"); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("action [Kick]: argument [distance]")));
  ASSERT_NE(dut.Find("Kick"), nullptr);
  EXPECT_EQ(dut.Find("Kick")->args.size(), 4u);
  EXPECT_EQ(dut.Find("Nothing"), nullptr);
  // A plain factory cannot carry declared arguments.
  EXPECT_THAT(
      [&] {
        dut.Register(ActionManifest{"Bad", "", {}, kKickArgs},
                     PlainActionFactory([] { return std::unique_ptr<PrimitiveAction>(); }));
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("declares arguments")));
}

}  // namespace
}  // namespace petrel::cortex
