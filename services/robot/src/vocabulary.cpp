#include "petrel/robot/vocabulary.h"

#include <stdexcept>

#include "petrel/atlas/primitive_actions.h"
#include "petrel/robot/team_actions.h"
#include "petrel/wisdom/predicate_table.h"

namespace petrel::robot {

void RegisterVocabulary(const VocabularyBindings& b, Vocabulary* out) {
  if (b.world == nullptr || b.memory == nullptr || b.host == nullptr) {
    throw std::invalid_argument("RegisterVocabulary: world, memory and host must be given");
  }
  for (const wisdom::PredicateInfo& p : wisdom::AllPredicates()) {
    out->predicates.Register(p.name, wisdom::BindPredicate(p, *b.world, b.memory), p.doc);
  }
  RegisterTeamActions(TeamActionEnvironment{b.world, b.relay, b.failures}, &out->actions);
  atlas::RegisterPrimitiveActions(b.host, &out->actions);
}

}  // namespace petrel::robot
