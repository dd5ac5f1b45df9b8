#pragma once
/// @file
/// Primitive actions by name, the way BehaviorTree.CPP registers nodes: a
/// factory per name plus a manifest (what it does, the events it raises, the
/// arguments it takes) that tools list (`manifests()`) and the loader checks
/// every action place against.

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "petrel/cortex/action_args.h"
#include "petrel/cortex/primitive_action.h"

namespace petrel::cortex {

/// Makes one instance of an action with its checked arguments (every argument
/// of the manifest, given or defaulted).
using ActionFactory = std::function<std::unique_ptr<PrimitiveAction>(const ActionArgs& args)>;
/// Makes one instance of an action that takes no arguments.
using PlainActionFactory = std::function<std::unique_ptr<PrimitiveAction>()>;

/// What an action is, for listings and checks.
struct ActionManifest {
  std::string name;                 ///< e.g. "Move2Ball"
  std::string description;          ///< one line, may be empty
  std::vector<std::string> events;  ///< events it may raise into its net
  ArgList args;                     ///< the arguments it takes (action_args.h)
  /// A stand-in that takes whatever arguments a place gives, unchecked (tools
  /// that run nets without their real actions, as `pnet run`).
  bool takes_any_arguments = false;
};

/// Holds the primitive actions BehaviorExecutor nets may name.
class ActionRegistry {
 public:
  ActionRegistry() = default;
  ActionRegistry(const ActionRegistry&) = delete;
  ActionRegistry& operator=(const ActionRegistry&) = delete;
  ActionRegistry(ActionRegistry&&) = default;
  ActionRegistry& operator=(ActionRegistry&&) = default;

  /// Registers @p factory under `manifest.name`.
  /// @throws std::invalid_argument("action [Move2Ball] already registered") on
  /// a duplicate, and for an empty factory or a name that is empty or has
  /// characters other than letters, digits and _.
  void Register(ActionManifest manifest, ActionFactory factory);
  /// Registers an action without arguments (`manifest.args` must be empty).
  void Register(ActionManifest manifest, PlainActionFactory factory);
  /// Registers @p factory under @p name with an empty manifest.
  void Register(std::string name, PlainActionFactory factory);
  /// Registers the default-constructible PrimitiveAction type @p T.
  template <class T>
  void Register(std::string name, std::string description = {}) {
    static_assert(std::is_base_of_v<PrimitiveAction, T>,
                  "[ActionRegistry::Register<T>]: T must derive from "
                  "petrel::cortex::PrimitiveAction");
    static_assert(std::is_default_constructible_v<T>,
                  "[ActionRegistry::Register<T>]: T must be default-constructible; for "
                  "actions that take arguments, register a manifest and a factory:\n"
                  "  registry.Register(manifest, [](const ActionArgs& a) { ... });");
    Register(ActionManifest{std::move(name), std::move(description), {}, {}},
             [] { return std::make_unique<T>(); });
  }

  bool Contains(std::string_view name) const;
  /// The manifest of @p name, or nullptr. Nullable result.
  const ActionManifest* Find(std::string_view name) const;
  /// A new instance of action @p name with @p given arguments, checked with
  /// BindArgs() against its manifest (defaults fill the rest).
  /// @throws std::out_of_range if @p name is not registered,
  /// std::invalid_argument naming a bad or missing argument.
  std::unique_ptr<PrimitiveAction> Create(
      std::string_view name, const std::vector<std::pair<std::string, ArgValue>>& given = {}) const;
  /// A new instance of @p name with @p args as they are (already bound).
  std::unique_ptr<PrimitiveAction> CreateBound(std::string_view name, const ActionArgs& args) const;
  /// Every registered action, sorted by name.
  std::vector<ActionManifest> manifests() const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    ActionManifest manifest;
    ActionFactory factory;
  };
  std::unordered_map<std::string, Entry> entries_;
};

}  // namespace petrel::cortex
