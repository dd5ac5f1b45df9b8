#pragma once
/// @file
/// The thesis' label conventions (3.1.2): what a place or transition is, read
/// from the prefix of its label.
///
/// A label has a prefix when it starts with lower-case letters followed by a
/// dot and the rest is not empty (`action.Kick`). Labels such as `t10.2` (a
/// digit before the dot) or `P.3` have no prefix and name memory places or
/// immediate transitions, so P/T nets from other tools load unchanged.

#include <optional>
#include <string>
#include <string_view>

#include "petrel/cortex/place.h"
#include "petrel/cortex/transition.h"

namespace petrel::cortex {

/// What a label says about its place or transition.
template <class Kind>
struct LabelClass {
  Kind kind{};
  std::string base_name;  ///< the label without prefix (and without NOT_)
  /// Action places: the text between the parentheses of `action.X(...)`
  /// (action_args.h), empty when there are none. Checked for syntax here; the
  /// loader checks the names and types against the action's manifest.
  std::string arguments;
  /// Why the label is not valid (unknown prefix, empty name, ...); empty when valid.
  std::string error;
  /// What a valid label would look like, for messages.
  std::string expected;
};

/// Classifies a place label: `action.X[#suffix][(args)]`, `role.X[#suffix]`,
/// `behavior.X[#suffix]`, `macro.X[#suffix]`, `predicate.X`, `predicate.NOT_X`,
/// `GOAL_REACHED`, `GOAL_NOT_REACHED`, or a memory place.
LabelClass<PlaceKind> ClassifyPlaceLabel(std::string_view label);
/// Classifies a transition label: `event.X`, `GOAL_REACHED[_suffix]`,
/// `GOAL_NOT_REACHED[_suffix]`, or an immediate transition.
LabelClass<TransitionKind> ClassifyTransitionLabel(std::string_view label);

/// Natural order: digit runs compare by value, so `T2` < `T10`; ties are broken
/// by plain character order so distinct strings never compare equal.
bool NaturalLess(std::string_view a, std::string_view b);

}  // namespace petrel::cortex
