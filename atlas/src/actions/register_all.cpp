#include "petrel/atlas/primitive_actions.h"
#include "petrel/atlas/team_situation.h"
#include "registration.h"

namespace petrel::atlas {

void RegisterPrimitiveActions(ActionHost* host, cortex::ActionRegistry* registry) {
  const internal::Registrar r{host, registry};
  internal::RegisterBallActions(r);
  internal::RegisterAttackActions(r);
  internal::RegisterDefendActions(r);
  internal::RegisterSetPieceActions(r);
}

const std::vector<std::string>& PrimitiveActionNames() {
  static const std::vector<std::string> kNames = [] {
    // The registration order of a throw-away registry.
    ActionHost host;
    cortex::ActionRegistry registry;
    RegisterPrimitiveActions(&host, &registry);
    std::vector<std::string> names;
    for (const cortex::ActionManifest& m : registry.manifests()) names.push_back(m.name);
    return names;
  }();
  return kNames;
}

}  // namespace petrel::atlas
