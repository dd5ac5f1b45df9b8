#pragma once
/// @file
/// Registration of atlas's primitive actions in the robot's one action
/// registry (cortex::ActionRegistry), each bound to the robot's ActionHost.
/// The nets name them in `action.` places; the loader checks every place
/// against the manifest made here (arguments included).

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "petrel/atlas/action.h"
#include "petrel/atlas/action_host.h"
#include "petrel/cortex/action_registry.h"

namespace petrel::atlas {

/// Registers T under @p name in @p registry: its manifest (T::Doc(),
/// T::ProvidedArgs()) and a factory that makes T from the place's arguments
/// and binds it to @p host.
/// @pre host and registry are not null; @p host outlives the actions.
/// @throws std::invalid_argument if @p name is registered already.
template <typename T>
void RegisterAction(const std::string& name, ActionHost* host, cortex::ActionRegistry* registry) {
  static_assert(std::is_base_of_v<Action, T>, "[RegisterAction]: T must derive from atlas::Action");
  static_assert(std::is_same_v<decltype(T::ProvidedArgs()), ArgList>,
                "[RegisterAction]: you MUST implement the static method:\n"
                "  ArgList ProvidedArgs();\n");
  static_assert(std::is_convertible_v<decltype(T::Doc()), std::string>,
                "[RegisterAction]: you MUST implement the static method:\n"
                "  const char* Doc();\n");
  static_assert(std::is_constructible_v<T, const ActionArgs&>,
                "[RegisterAction]: T needs a constructor T(const ActionArgs&)");
  registry->Register(cortex::ActionManifest{name, T::Doc(), {}, T::ProvidedArgs()},
                     [host](const ActionArgs& args) {
                       auto action = std::make_unique<T>(args);
                       action->Bind(host);
                       return action;
                     });
}

/// Registers every primitive action of the thesis' tables 6-19 that moves the
/// body (the Send actions are the team's: services/robot's team actions), plus
/// Move2Pose, bound to @p host.
void RegisterPrimitiveActions(ActionHost* host, cortex::ActionRegistry* registry);

/// The names RegisterPrimitiveActions() registers, in its order.
const std::vector<std::string>& PrimitiveActionNames();

}  // namespace petrel::atlas
