#include "petrel/cortex/action_registry.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace petrel::cortex {
namespace {

bool IsName(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  });
}

}  // namespace

void ActionRegistry::Register(ActionManifest manifest, ActionFactory factory) {
  const std::string& name = manifest.name;
  if (!IsName(name)) {
    throw std::invalid_argument("action [" + name + "]: a name needs letters, digits and _ only");
  }
  if (!factory) throw std::invalid_argument("action [" + name + "] has no factory");
  if (entries_.count(name) != 0) {
    throw std::invalid_argument("action [" + name + "] already registered");
  }
  std::string key = name;
  entries_.emplace(std::move(key), Entry{std::move(manifest), std::move(factory)});
}

void ActionRegistry::Register(ActionManifest manifest, PlainActionFactory factory) {
  if (!manifest.args.empty()) {
    throw std::invalid_argument("action [" + manifest.name +
                                "] declares arguments: register a factory that takes them");
  }
  if (!factory) throw std::invalid_argument("action [" + manifest.name + "] has no factory");
  Register(std::move(manifest),
           ActionFactory([f = std::move(factory)](const ActionArgs& /*args*/) { return f(); }));
}

void ActionRegistry::Register(std::string name, PlainActionFactory factory) {
  Register(ActionManifest{std::move(name), {}, {}, {}}, std::move(factory));
}

bool ActionRegistry::Contains(std::string_view name) const {
  return entries_.count(std::string(name)) != 0;
}

const ActionManifest* ActionRegistry::Find(std::string_view name) const {
  const auto it = entries_.find(std::string(name));
  return it == entries_.end() ? nullptr : &it->second.manifest;
}

std::unique_ptr<PrimitiveAction> ActionRegistry::Create(
    std::string_view name, const std::vector<std::pair<std::string, ArgValue>>& given) const {
  const ActionManifest* manifest = Find(name);
  if (manifest == nullptr) {
    throw std::out_of_range("action [" + std::string(name) + "] is not registered");
  }
  ActionArgs args;
  try {
    if (manifest->takes_any_arguments) {
      for (const auto& [key, value] : given) args.Set(key, value);
      return CreateBound(name, args);
    }
    args = BindArgs(manifest->args, given);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("action [" + std::string(name) + "]: " + e.what());
  }
  return CreateBound(name, args);
}

std::unique_ptr<PrimitiveAction> ActionRegistry::CreateBound(std::string_view name,
                                                             const ActionArgs& args) const {
  const auto it = entries_.find(std::string(name));
  if (it == entries_.end()) {
    throw std::out_of_range("action [" + std::string(name) + "] is not registered");
  }
  std::unique_ptr<PrimitiveAction> action = it->second.factory(args);
  if (!action) {
    throw std::runtime_error("the factory of action [" + std::string(name) + "] returned null");
  }
  return action;
}

std::vector<ActionManifest> ActionRegistry::manifests() const {
  std::vector<ActionManifest> out;
  for (const auto& [name, entry] : entries_) out.push_back(entry.manifest);
  std::sort(out.begin(), out.end(),
            [](const ActionManifest& a, const ActionManifest& b) { return a.name < b.name; });
  return out;
}

}  // namespace petrel::cortex
