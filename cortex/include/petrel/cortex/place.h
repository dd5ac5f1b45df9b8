#pragma once
/// @file
/// A place of a net and the kinds its label prefix gives it (thesis 3.1.2).

#include <optional>
#include <string>
#include <string_view>

#include "petrel/cortex/geometry.h"

namespace petrel::cortex {

/// What a place stands for, taken from its label.
enum class PlaceKind {
  kMemory,  ///< no prefix: an internal memory, e.g. `DynamicPassControl`
  /// `action.<Name>`: runs the primitive action <Name>, at any level. In nets
  /// of the thesis' convention (before `role.` and `behavior.`), an action
  /// place of a TeamOrganizer or BehaviorCoordinator net that names a net runs
  /// that role or behaviour net instead (`pnet convert --prefixes` rewrites it).
  kAction,
  kRole,              ///< `role.<Name>`: runs the role net <Name> (in TeamOrganizer nets)
  kBehavior,          ///< `behavior.<Name>`: runs the behaviour net <Name> (in role nets)
  kPredicate,         ///< `predicate.<Name>`: marked while the world evaluation holds
  kNegatedPredicate,  ///< `predicate.NOT_<Name>`: marked while it does not hold
  kMacro,             ///< `macro.<Name>`: runs the sub-net <Name> at the same level
  kGoalReached,       ///< `GOAL_REACHED`: success end of a macro net
  kGoalNotReached,    ///< `GOAL_NOT_REACHED`: failure end of a macro net
};

/// The lower-case name of @p kind ("memory", "action", "predicate", ...).
std::string_view PlaceKindName(PlaceKind kind);

/// Whether a place of @p kind starts something at the level below (or beside) it.
constexpr bool IsChildPlace(PlaceKind kind) {
  return kind == PlaceKind::kAction || kind == PlaceKind::kRole || kind == PlaceKind::kBehavior ||
         kind == PlaceKind::kMacro;
}
/// Whether a place of @p kind is half of a predicate pair.
constexpr bool IsPredicatePlace(PlaceKind kind) {
  return kind == PlaceKind::kPredicate || kind == PlaceKind::kNegatedPredicate;
}

/// A place as read from PNML or built in code. Plain data; PetriNet keeps the
/// invariants (unique ids, kind consistent with the label).
struct Place {
  std::string id;    ///< PNML id, unique among the net's places and transitions
  std::string name;  ///< the label; its prefix gives `kind` (the id when the file has none)
  PlaceKind kind = PlaceKind::kMemory;  ///< set by PetriNet::AddPlace from `name`
  /// The label without its prefix: `Move2Ball` for `action.Move2Ball`, `SeeBall`
  /// for both `predicate.SeeBall` and `predicate.NOT_SeeBall`. Set by AddPlace.
  std::string base_name;
  /// Action places: the arguments of `action.Kick(strength=0.5)`, the text
  /// between the parentheses (`strength=0.5`); empty without. Set by AddPlace.
  std::string arguments;
  int initial_tokens = 0;            ///< initial marking (>= 0)
  int capacity = 0;                  ///< PIPE2 capacity; 0 means unbounded
  std::optional<Point> position;     ///< centre in the drawing
  std::optional<Point> name_offset;  ///< label offset in the drawing
  std::string page_id;               ///< ISO page holding it (empty for PIPE2)
  int source_line = 0;               ///< line in the file it was read from (0: built in code)
};

}  // namespace petrel::cortex
