#pragma once
/// @file
/// Every wisdom predicate (wisdom::AllPredicates(), docs/wisdom.md) in a
/// cortex::PredicateRegistry, evaluated on one robot's world model.

#include "petrel/cortex/predicate_registry.h"
#include "petrel/wisdom/predicate_memory.h"
#include "petrel/wisdom/world_model.h"

namespace petrel::robot {

/// Registers every predicate of wisdom's table, bound to @p world and @p memory
/// (both must outlive @p registry's use). @pre memory != nullptr.
/// @throws std::invalid_argument if one is registered already.
void RegisterWisdomPredicates(const wisdom::WorldModel& world, wisdom::PredicateMemory* memory,
                              cortex::PredicateRegistry* registry);

}  // namespace petrel::robot
