#pragma once
/// @file
/// Measures on a GSPN's markings, as `pnet solve --measure NAME=EXPR` takes
/// them: `tokens(P)` (expected tokens), `prob(P==k && Q>=j ...)` (probability
/// of a condition on the marking) and `throughput(T)` (firing rate of a timed
/// transition).

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "petrel/cortex/analysis/gspn_state_space.h"
#include "petrel/cortex/ids.h"

namespace petrel::cortex {

/// A measure that does not parse or names an unknown place or transition.
class MeasureError : public std::invalid_argument {
 public:
  /// @p column is 1-based, into the whole `NAME=EXPR` text.
  MeasureError(const std::string& what, int column)
      : std::invalid_argument(what), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
};

enum class MeasureKind { kTokens, kProbability, kThroughput };

/// One comparison `P op k` of a prob(...) condition.
struct MeasureCondition {
  enum class Op { kEqual, kNotEqual, kGreaterEqual, kLessEqual, kGreater, kLess };
  PlaceId place;
  Op op = Op::kEqual;
  int value = 0;

  bool Holds(int tokens) const;
};

/// A parsed measure.
///
/// Grammar (whitespace is ignored between tokens):
///
///     spec      := name '=' expr
///     expr      := 'tokens(' place ')' | 'throughput(' transition ')'
///                | 'prob(' condition ('&&' condition)* ')'
///     condition := place (('==' | '!=' | '>=' | '<=' | '>' | '<') integer)?
///
/// A condition without a comparison means `place >= 1`.
struct Measure {
  std::string name;        ///< before the '='
  std::string expression;  ///< after the '=', as written
  MeasureKind kind = MeasureKind::kTokens;
  PlaceId place;                             ///< kTokens
  TransitionId transition;                   ///< kThroughput
  std::vector<MeasureCondition> conditions;  ///< kProbability, all must hold
};

/// Finds a place or transition by name. @throws std::invalid_argument if none.
using PlaceLookup = std::function<PlaceId(std::string_view name)>;
using TransitionLookup = std::function<TransitionId(std::string_view name)>;

/// Parses @p spec. @throws MeasureError with the column of the problem.
Measure ParseMeasure(std::string_view spec, const PlaceLookup& places,
                     const TransitionLookup& transitions);

/// The measure's value in every tangible state of @p space, so that its
/// expectation under a distribution pi is pi . rewards.
/// @throws std::invalid_argument for throughput() of an immediate transition.
std::vector<double> MeasureRewards(const Measure& measure, const GspnStateSpace& space);

}  // namespace petrel::cortex
