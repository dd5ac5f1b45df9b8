// Tests for cortex/src/rate_expression.cpp.

#include "petrel/cortex/rate_expression.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "petrel/cortex/marking.h"

namespace petrel::cortex {
namespace {

using testing::HasSubstr;

std::optional<PlaceId> Resolve(std::string_view name) {
  if (name == "Queue") return PlaceId(0);
  if (name == "Servers" || name == "p1") return PlaceId(1);
  return std::nullopt;
}

double Eval(const std::string& text, int queue, int servers) {
  return RateExpression::Parse(text, Resolve).Evaluate(Marking(std::vector<int>{queue, servers}));
}

TEST(RateExpressionTest, EvaluatesOverTheMarking) {
  EXPECT_EQ(Eval("2.5", 0, 0), 2.5);
  EXPECT_EQ(Eval("#(Queue) * 0.5", 4, 0), 2.0);
  EXPECT_EQ(Eval("min(#(Queue), #(Servers)) * 3", 5, 2), 6.0);
  EXPECT_EQ(Eval("max(1, #(Queue), #( p1 ))", 0, 7), 7.0);
  EXPECT_EQ(Eval("(1 + 2) * 3 - 4 / 2", 0, 0), 7.0);
  EXPECT_EQ(Eval("-#(Queue) + 10", 3, 0), 7.0);
  EXPECT_EQ(Eval("2 - 1 - 1", 0, 0), 0.0);  // left associative
}

TEST(RateExpressionTest, KnowsWhatItReads) {
  const RateExpression dut = RateExpression::Parse("#(Queue) + #(Queue) * #(Servers)", Resolve);
  EXPECT_FALSE(dut.is_constant());
  EXPECT_EQ(dut.places(), (std::vector<PlaceId>{PlaceId(0), PlaceId(1)}));
  EXPECT_EQ(dut.text(), "#(Queue) + #(Queue) * #(Servers)");
  EXPECT_TRUE(RateExpression::Constant(1.0).is_constant());
  EXPECT_EQ(RateExpression::Constant(0.1).text(), "0.1");
}

TEST(RateExpressionTest, ReportsWhereItDoesNotParse) {
  auto column = [](const std::string& text) {
    try {
      RateExpression::Parse(text, Resolve);
    } catch (const RateExpressionError& e) {
      return e.column();
    }
    return 0;
  };
  EXPECT_EQ(column("2 *"), 4);
  EXPECT_EQ(column("2 $ 3"), 3);
  EXPECT_EQ(column("#(Nope)"), 3);  // at the name
  EXPECT_EQ(column("sqrt(2)"), 1);
  EXPECT_EQ(column(""), 1);
  EXPECT_THAT([] { RateExpression::Parse("min(1,", Resolve); },
              testing::ThrowsMessage<RateExpressionError>(HasSubstr("unexpected end")));
  EXPECT_THAT([] { RateExpression::Parse("#(Queue", Resolve); },
              testing::ThrowsMessage<RateExpressionError>(HasSubstr("unclosed #(")));
}

TEST(RateExpressionTest, DivisionByZeroIsAnError) {
  const RateExpression dut = RateExpression::Parse("1 / #(Queue)", Resolve);
  EXPECT_THROW(dut.Evaluate(Marking(std::vector<int>{0, 0})), std::domain_error);
}

TEST(RateExpressionTest, DeepExpressionsEvaluate) {
  std::string text;
  for (int i = 0; i < 40; ++i) text += "(1 + ";
  text += "0";
  for (int i = 0; i < 40; ++i) text += ")";
  EXPECT_EQ(Eval(text, 0, 0), 40.0);
}

// Found by tests/fuzz (fuzz_expressions): 4046 '(' overflowed the stack of
// the recursive descent. Nesting is bounded; 150 levels still evaluate.
TEST(RateExpressionTest, NestingIsBoundedInsteadOfOverflowingTheStack) {
  for (const char open : {'(', '-'}) {
    const std::string text = std::string(4046, open) + "1";
    try {
      RateExpression::Parse(text, Resolve);
      ADD_FAILURE() << "accepted " << open;
    } catch (const RateExpressionError& e) {
      EXPECT_THAT(e.what(), HasSubstr("nested deeper than 200 levels"));
      EXPECT_EQ(e.column(), 201);
    }
  }
  EXPECT_EQ(Eval(std::string(150, '(') + "2" + std::string(150, ')'), 0, 0), 2.0);
  EXPECT_EQ(Eval(std::string(150, '-') + "2", 0, 0), 2.0);
}

}  // namespace
}  // namespace petrel::cortex
