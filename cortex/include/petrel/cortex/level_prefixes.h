#pragma once
/// @file
/// The prefixes `role.`, `behavior.` and `action.` by level (the thesis'
/// future work, chapter 6): a TeamOrganizer net runs roles, a role net runs
/// behaviours, and `action.` is only ever a primitive action. The thesis'
/// nets wrote `action.` at every level; this rewrites them.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "petrel/cortex/level.h"
#include "petrel/cortex/net.h"

namespace petrel::cortex {

/// One place label rewritten: from the old label to the new.
struct PrefixChange {
  std::string place_id;
  std::string from;
  std::string to;
};

/// Whether @p net is written in the prefixes' convention: it has a `role.` or
/// a `behavior.` place. In such a net an `action.` place is a primitive action
/// at any level; in a net without one, an `action.` place above the behaviour
/// level that names a net runs it (the thesis' convention).
bool UsesLevelPrefixes(const PetriNet& net);

/// Rewrites @p net, a net of @p level in the thesis' convention: each
/// `action.X` place (with its `#suffix`) whose X @p is_net says is a net
/// becomes `role.X` in a TeamOrganizer net and `behavior.X` in a role
/// (BehaviorCoordinator) net. Action places naming no net are primitive
/// actions and stay; behaviour (BehaviorExecutor) nets, `macro.` and every
/// other place stay. Idempotent. Returns the changes, in place order.
std::vector<PrefixChange> ConvertToLevelPrefixes(
    PetriNet* net, Level level, const std::function<bool(const std::string& name)>& is_net);

}  // namespace petrel::cortex
