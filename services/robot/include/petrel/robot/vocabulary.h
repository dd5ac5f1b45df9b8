#pragma once
/// @file
/// The vocabulary of a robot's nets, registered once: every predicate of
/// wisdom (docs/wisdom.md) bound to the robot's world model, the team's
/// actions (team_actions.h) acting on it, and atlas's primitive actions bound
/// to the robot's body. A Robot is composed with it; tests check the team's
/// nets against exactly this.

#include <string>
#include <vector>

#include "petrel/atlas/action_host.h"
#include "petrel/cortex/action_registry.h"
#include "petrel/cortex/predicate_registry.h"
#include "petrel/robot/event_relay.h"
#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::robot {

/// The registries of one robot.
struct Vocabulary {
  cortex::PredicateRegistry predicates;
  cortex::ActionRegistry actions;
};

/// What the vocabulary is bound to; everything must outlive the registries' use.
struct VocabularyBindings {
  wisdom::WorldModel* world = nullptr;           ///< not null
  wisdom::PredicateMemory* memory = nullptr;     ///< not null
  atlas::ActionHost* host = nullptr;             ///< not null: the body's
  EventRelay* relay = nullptr;                   ///< nullable: team events to the running net only
  std::vector<std::string>* failures = nullptr;  ///< nullable: why team actions failed
};

/// Registers every wisdom predicate, team action and atlas primitive action in
/// @p out. @pre the non-nullable bindings are set.
/// @throws std::invalid_argument on a name registered twice (a team action
/// and an atlas action may not share a name).
void RegisterVocabulary(const VocabularyBindings& bindings, Vocabulary* out);

}  // namespace petrel::robot
