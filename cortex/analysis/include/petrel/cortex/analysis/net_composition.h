#pragma once
/// @file
/// Composition of a behaviour net with environment and action models into one
/// GSPN (thesis 2.1.4), and name lookup in the composed net.
///
/// Rules: every predicate place with the same label is one place; every other
/// place and every transition stays distinct. An action model is a net with
/// an action place `action.A` that is only a running condition (each of its
/// arcs is one half of an input/output pair of the same transition): it runs
/// once for every place `action.A` of the other nets that is not itself a
/// running condition, bound to it. A predicate pair starts true when any
/// file marks `predicate.X`, else false (`predicate.NOT_X` marked).

#include <string>
#include <string_view>
#include <vector>

#include "petrel/cortex/ids.h"
#include "petrel/cortex/net.h"
#include "petrel/cortex/pnml.h"
#include "petrel/cortex/rate_expression.h"

namespace petrel::cortex {

/// An input net and the file it came from (for names and messages).
struct NetSource {
  std::string file;
  PetriNet net;
};

/// One copy of an input net inside the composition.
struct NetInstance {
  std::string name;  ///< the file stem, with `@owner` when an action model runs several times
  std::string file;  ///< the file it came from
  /// `A` of the action model's running condition `action.A`; empty for other nets.
  std::string action;
  /// The place its running condition is bound to (invalid when it stands alone).
  PlaceId bound_to;
  std::vector<PlaceId> places;            ///< composed place of each input place, by input id
  std::vector<TransitionId> transitions;  ///< composed transition of each input transition
};

/// The composed net and where everything in it came from.
struct ComposedNet {
  PetriNet net;
  std::vector<NetInstance> instances;
  std::vector<int> place_instance;       ///< instance of each place (-1: merged predicate)
  std::vector<int> transition_instance;  ///< instance of each transition
  /// The input nets, in input order (instances refer to them).
  std::vector<NetSource> inputs;
  std::vector<int> instance_input;  ///< input index of each instance

  /// `instance:label` of a place or transition (the label alone for merged predicates).
  std::string QualifiedName(PlaceId p) const;
  std::string QualifiedName(TransitionId t) const;

  /// The place called @p name: a composed id, `instance:label`, a label that
  /// only one place has, or `X` for `predicate.X` / `action.X`.
  /// @throws std::invalid_argument naming the candidates when there is none or several.
  PlaceId FindPlace(std::string_view name) const;
  /// The transition called @p name (a composed id, `instance:label` or a unique label).
  /// @throws std::invalid_argument as FindPlace().
  TransitionId FindTransition(std::string_view name) const;
  /// Parses a rate for @p t; `#(P)` is looked up in t's own input net first,
  /// then in the composition. @throws RateExpressionError.
  RateExpression ParseRate(TransitionId t, std::string_view text) const;

  /// Makes @p t timed with @p rate (rebuilds `net`; ids stay the same).
  void SetRate(TransitionId t, RateExpression rate);
  /// Sets the random-switch weight of immediate @p t. @pre weight >= 0.
  void SetWeight(TransitionId t, double weight);
};

/// Composes @p inputs (at least one) by the rules above.
/// @throws std::invalid_argument when an action model reads several actions'
/// places as running conditions, action models depend on each other in a
/// cycle, or one file marks both places of a predicate pair.
ComposedNet ComposeNets(std::vector<NetSource> inputs);

/// Reads every file (PNML in either dialect, without the execution rules'
/// validation) and composes them. @throws LoadError, std::invalid_argument.
ComposedNet ComposeFiles(const std::vector<std::string>& paths);

}  // namespace petrel::cortex
