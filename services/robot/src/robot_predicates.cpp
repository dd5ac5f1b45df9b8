#include "petrel/robot/robot_predicates.h"

#include "petrel/wisdom/predicate_table.h"

namespace petrel::robot {

void RegisterWisdomPredicates(const wisdom::WorldModel& world, wisdom::PredicateMemory* memory,
                              cortex::PredicateRegistry* registry) {
  for (const wisdom::PredicateInfo& p : wisdom::AllPredicates()) {
    registry->Register(p.name, wisdom::BindPredicate(p, world, memory), p.doc);
  }
}

}  // namespace petrel::robot
