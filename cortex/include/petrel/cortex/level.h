#pragma once
/// @file
/// The three levels of the cortex (thesis 3.1.1): a TeamOrganizer net runs
/// roles (`role.` places), a role net behaviours (`behavior.`), a behaviour
/// net primitive actions (`action.`). In the thesis' convention every one of
/// them was an `action.` place, whose meaning came from the level.

#include <optional>
#include <string_view>

#include "petrel/cortex/place.h"

namespace petrel::cortex {

constexpr int kMaxHierarchyLevels = 3;

enum class Level {
  kTeamOrganizer,        ///< tactic nets: `role.` places (old convention: `action.`)
  kBehaviorCoordinator,  ///< role nets: `behavior.` places (old convention: `action.`)
  kBehaviorExecutor,     ///< behaviour nets: `action.` places are primitive actions
};

/// "team_organizer", "behavior_coordinator", "behavior_executor".
std::string_view LevelName(Level level);
/// The inverse of LevelName(); nullopt for anything else.
std::optional<Level> ParseLevel(std::string_view name);
/// What an `action.` place names at @p level in the old convention: "role",
/// "behaviour" or "action".
std::string_view ActionPlaceMeaning(Level level);
/// The place kind that runs the nets of the level below @p level: kRole,
/// kBehavior, or kAction for behaviour nets (which run primitive actions).
PlaceKind ChildPlaceKind(Level level);

}  // namespace petrel::cortex
