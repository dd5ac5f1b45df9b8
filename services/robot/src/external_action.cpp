#include "petrel/robot/external_action.h"

#include <memory>

namespace petrel::robot {

void RegisterExternalActions(const std::vector<std::string>& names,
                             cortex::ActionRegistry* registry) {
  for (const std::string& name : names) {
    if (registry->Contains(name)) continue;
    registry->Register(cortex::ActionManifest{name, "run outside the decision core", {}, {}},
                       [] { return std::make_unique<ExternalAction>(); });
  }
}

}  // namespace petrel::robot
