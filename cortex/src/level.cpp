#include "petrel/cortex/level.h"

namespace petrel::cortex {

std::string_view LevelName(Level level) {
  switch (level) {
    case Level::kTeamOrganizer: return "team_organizer";
    case Level::kBehaviorCoordinator: return "behavior_coordinator";
    case Level::kBehaviorExecutor: return "behavior_executor";
  }
  return "?";
}

std::optional<Level> ParseLevel(std::string_view name) {
  for (Level level :
       {Level::kTeamOrganizer, Level::kBehaviorCoordinator, Level::kBehaviorExecutor}) {
    if (LevelName(level) == name) return level;
  }
  return std::nullopt;
}

std::string_view ActionPlaceMeaning(Level level) {
  switch (level) {
    case Level::kTeamOrganizer: return "role";
    case Level::kBehaviorCoordinator: return "behaviour";
    case Level::kBehaviorExecutor: return "action";
  }
  return "?";
}

PlaceKind ChildPlaceKind(Level level) {
  switch (level) {
    case Level::kTeamOrganizer: return PlaceKind::kRole;
    case Level::kBehaviorCoordinator: return PlaceKind::kBehavior;
    case Level::kBehaviorExecutor: return PlaceKind::kAction;
  }
  return PlaceKind::kAction;
}

}  // namespace petrel::cortex
