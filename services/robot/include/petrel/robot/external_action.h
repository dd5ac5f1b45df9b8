#pragma once
/// @file
/// ExternalAction: a primitive action whose effect is produced outside the
/// decision core: motion and device actions (Move2Ball, Kick, ...). The core
/// only reports that it is marked (RobotTick::external); whoever owns the
/// robot's body makes it happen: the robot service by handing the name to
/// atlas::RobotRuntime::SetAction(), the scenarios' world by moving its
/// robots and ball.

#include <string>
#include <vector>

#include "petrel/cortex/action_registry.h"

namespace petrel::robot {

class ExternalAction final : public cortex::PrimitiveAction {
 public:
  void Start(cortex::ActionContext& /*context*/) override {}
  void Step(cortex::ActionContext& /*context*/) override {}
  void Stop(cortex::ActionContext& /*context*/) override {}
};

/// Registers every name of @p names not registered yet as an ExternalAction.
void RegisterExternalActions(const std::vector<std::string>& names,
                             cortex::ActionRegistry* registry);

}  // namespace petrel::robot
