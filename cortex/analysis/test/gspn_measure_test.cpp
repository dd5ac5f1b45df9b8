// Tests for cortex/analysis/src/gspn_measure.cpp.

#include "petrel/cortex/analysis/gspn_measure.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace petrel::cortex {
namespace {

PlaceId Places(std::string_view name) {
  if (name == "P") return PlaceId(0);
  if (name == "predicate.Q") return PlaceId(1);
  throw std::invalid_argument("no place named '" + std::string(name) + "'");
}

TransitionId Transitions(std::string_view name) {
  if (name == "T") return TransitionId(0);
  throw std::invalid_argument("no transition named '" + std::string(name) + "'");
}

Measure Parse(const std::string& spec) {
  return ParseMeasure(spec, Places, Transitions);
}

int ErrorColumn(const std::string& spec) {
  try {
    Parse(spec);
  } catch (const MeasureError& e) {
    return e.column();
  }
  return 0;
}

TEST(GspnMeasureTest, ParsesTheThreeKinds) {
  const Measure tokens = Parse(" n = tokens( P ) ");
  EXPECT_EQ(tokens.name, "n");
  EXPECT_EQ(tokens.kind, MeasureKind::kTokens);
  EXPECT_EQ(tokens.place, PlaceId(0));
  const Measure t = Parse("x=throughput(T)");
  EXPECT_EQ(t.kind, MeasureKind::kThroughput);
  const Measure p = Parse("both=prob(P==2 && predicate.Q>=1&&P!=3 && P<4 && P>0 && P<=9)");
  ASSERT_EQ(p.conditions.size(), 6u);
  EXPECT_EQ(p.conditions[0].op, MeasureCondition::Op::kEqual);
  EXPECT_EQ(p.conditions[1].place, PlaceId(1));
  EXPECT_TRUE(p.conditions[0].Holds(2));
  EXPECT_FALSE(p.conditions[2].Holds(3));
  const Measure bare = Parse("q=prob(P)");
  EXPECT_EQ(bare.conditions[0].op, MeasureCondition::Op::kGreaterEqual);
  EXPECT_EQ(bare.conditions[0].value, 1);
}

TEST(GspnMeasureTest, ReportsTheColumnOfTheProblem) {
  EXPECT_EQ(ErrorColumn("tokens(P)"), 10);        // no '='
  EXPECT_EQ(ErrorColumn("=tokens(P)"), 1);        // no name
  EXPECT_EQ(ErrorColumn("a=count(P)"), 3);        // unknown measure
  EXPECT_EQ(ErrorColumn("a=tokens(R)"), 10);      // unknown place
  EXPECT_EQ(ErrorColumn("a=prob(P=1)"), 9);       // '=' is not '=='
  EXPECT_EQ(ErrorColumn("a=prob(P==)"), 11);      // no count
  EXPECT_EQ(ErrorColumn("a=tokens(P) x"), 13);    // trailing text
  EXPECT_EQ(ErrorColumn("a=throughput(U)"), 14);  // unknown transition
  EXPECT_EQ(ErrorColumn("a b=tokens(P)"), 2);     // space in the name
  EXPECT_THAT([] { Parse("a=tokens(R)"); },
              testing::ThrowsMessage<MeasureError>(testing::HasSubstr("no place named 'R'")));
}

}  // namespace
}  // namespace petrel::cortex
