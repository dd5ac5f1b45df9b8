// `pnet solve`'s expressions: a transition's rate (PIPE2's marking-dependent
// rates, RateExpression) and a --measure NAME=EXPR (ParseMeasure). Input: byte
// 0 picks which; the rest is the text. Any text either parses or throws the
// parser's error with a column inside the text; a rate that parses evaluates
// (or reports a division by zero) on a few markings.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "petrel/cortex/analysis/gspn_measure.h"
#include "petrel/cortex/rate_expression.h"

using namespace petrel;

namespace {

constexpr const char* kPlaces[] = {"Queue", "Busy", "P0", "p_1"};
constexpr const char* kTransitions[] = {"Serve", "Arrive", "T0"};

template <typename Id, std::size_t N>
std::optional<Id> Find(const char* const (&names)[N], std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (name == names[i]) return Id(static_cast<int>(i));
  }
  return std::nullopt;
}

void FuzzRate(std::string_view text) {
  cortex::RateExpression e;
  try {
    e = cortex::RateExpression::Parse(
        text, [](std::string_view n) { return Find<cortex::PlaceId>(kPlaces, n); });
  } catch (const cortex::RateExpressionError& error) {
    PETREL_FUZZ_CHECK(error.column() >= 1 && error.column() <= static_cast<int>(text.size()) + 1,
                      std::to_string(error.column()) + ": " + error.what());
    return;
  }
  PETREL_FUZZ_CHECK(e.text() == text, e.text());
  static constexpr int kMarkings[][4] = {
      {0, 0, 0, 0}, {1, 2, 3, 4}, {2147483647, 0, 1, 2147483647}};
  for (const auto& tokens : kMarkings) {
    try {
      (void)e.Evaluate(tokens);
    } catch (const std::domain_error&) {
      // a division by zero: the documented error
    }
  }
}

void FuzzMeasure(std::string_view text) {
  try {
    const cortex::Measure m = cortex::ParseMeasure(
        text,
        [](std::string_view n) {
          if (auto id = Find<cortex::PlaceId>(kPlaces, n)) return *id;
          throw std::invalid_argument("no place '" + std::string(n) + "'");
        },
        [](std::string_view n) {
          if (auto id = Find<cortex::TransitionId>(kTransitions, n)) return *id;
          throw std::invalid_argument("no transition '" + std::string(n) + "'");
        });
    PETREL_FUZZ_CHECK(!m.name.empty(), "a measure without a name");
    if (m.kind == cortex::MeasureKind::kProbability) {
      PETREL_FUZZ_CHECK(!m.conditions.empty(), "prob() without a condition");
    }
  } catch (const cortex::MeasureError& error) {
    PETREL_FUZZ_CHECK(error.column() >= 1 && error.column() <= static_cast<int>(text.size()) + 1,
                      std::to_string(error.column()) + ": " + error.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  if (data[0] % 2 == 0) {
    FuzzRate(text);
  } else {
    FuzzMeasure(text);
  }
  return 0;
}
