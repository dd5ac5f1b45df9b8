#include "petrel/cortex/level_prefixes.h"

namespace petrel::cortex {

bool UsesLevelPrefixes(const PetriNet& net) {
  for (const Place& p : net.places()) {
    if (p.kind == PlaceKind::kRole || p.kind == PlaceKind::kBehavior) return true;
  }
  return false;
}

std::vector<PrefixChange> ConvertToLevelPrefixes(
    PetriNet* net, Level level, const std::function<bool(const std::string& name)>& is_net) {
  std::vector<PrefixChange> changes;
  const PlaceKind target = ChildPlaceKind(level);
  if (target == PlaceKind::kAction) return changes;  // behaviour nets run primitive actions
  const std::string prefix = std::string(PlaceKindName(target)) + ".";
  const std::string old_prefix = "action.";
  for (int i = 0; i < net->num_places(); ++i) {
    const Place& p = net->place(PlaceId(i));
    if (p.kind != PlaceKind::kAction || !is_net(p.base_name)) continue;
    if (p.name.rfind(old_prefix, 0) != 0) continue;  // a label the classifier read otherwise
    PrefixChange change{p.id, p.name, prefix + p.name.substr(old_prefix.size())};
    net->RenamePlace(PlaceId(i), change.to);
    changes.push_back(std::move(change));
  }
  return changes;
}

}  // namespace petrel::cortex
