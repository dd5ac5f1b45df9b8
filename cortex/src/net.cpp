#include "petrel/cortex/net.h"

#include <stdexcept>

#include "petrel/cortex/label.h"

namespace petrel::cortex {

void PetriNet::ClaimId(const std::string& id) {
  if (!ids_.emplace(id, 0).second) {
    throw std::invalid_argument("id [" + id + "] already used in net [" + id_ + "]");
  }
}

void PetriNet::AddPage(Page page) {
  if (page.id.empty()) throw std::invalid_argument("page without id in net [" + id_ + "]");
  ClaimId(page.id);
  pages_.push_back(std::move(page));
}

PlaceId PetriNet::AddPlace(Place place) {
  if (place.id.empty() && place.name.empty()) {
    throw std::invalid_argument("place without id or name in net [" + id_ + "]");
  }
  if (place.id.empty()) place.id = place.name;
  if (place.name.empty()) place.name = place.id;
  if (place.initial_tokens < 0) {
    throw std::invalid_argument("place [" + place.id + "] has a negative initial marking");
  }
  if (place.capacity < 0) {
    throw std::invalid_argument("place [" + place.id + "] has a negative capacity");
  }
  ClaimId(place.id);
  LabelClass<PlaceKind> label = ClassifyPlaceLabel(place.name);
  place.kind = label.kind;
  place.base_name = std::move(label.base_name);
  place.arguments = std::move(label.arguments);
  const PlaceId id(num_places());
  place_by_id_.emplace(place.id, id.value());
  places_.push_back(std::move(place));
  place_arcs_.emplace_back();
  return id;
}

void PetriNet::RenamePlace(PlaceId p, std::string name) {
  if (name.empty()) {
    throw std::invalid_argument("place [" + place(p).id + "] would have an empty label");
  }
  Place& target = places_[static_cast<std::size_t>(p.value())];
  LabelClass<PlaceKind> label = ClassifyPlaceLabel(name);
  target.name = std::move(name);
  target.kind = label.kind;
  target.base_name = std::move(label.base_name);
  target.arguments = std::move(label.arguments);
}

PlaceId PetriNet::AddPlace(std::string name, int initial_tokens) {
  Place place;
  place.id = name;
  place.name = std::move(name);
  place.initial_tokens = initial_tokens;
  return AddPlace(std::move(place));
}

TransitionId PetriNet::AddTransition(Transition transition) {
  if (transition.id.empty() && transition.name.empty()) {
    throw std::invalid_argument("transition without id or name in net [" + id_ + "]");
  }
  if (transition.id.empty()) transition.id = transition.name;
  if (transition.name.empty()) transition.name = transition.id;
  ClaimId(transition.id);
  LabelClass<TransitionKind> label = ClassifyTransitionLabel(transition.name);
  transition.kind = label.kind;
  transition.event_name =
      label.kind == TransitionKind::kEvent ? std::move(label.base_name) : std::string();
  const TransitionId id(num_transitions());
  transition_by_id_.emplace(transition.id, id.value());
  transitions_.push_back(std::move(transition));
  transition_arcs_.emplace_back();
  return id;
}

TransitionId PetriNet::AddTransition(std::string name) {
  Transition transition;
  transition.id = name;
  transition.name = std::move(name);
  return AddTransition(std::move(transition));
}

ArcId PetriNet::AddArc(Arc arc) {
  if (!arc.place.is_valid() || arc.place.value() >= num_places()) {
    throw std::out_of_range("arc [" + arc.id + "]: no place " + std::to_string(arc.place.value()) +
                            " in net [" + id_ + "]");
  }
  if (!arc.transition.is_valid() || arc.transition.value() >= num_transitions()) {
    throw std::out_of_range("arc [" + arc.id + "]: no transition " +
                            std::to_string(arc.transition.value()) + " in net [" + id_ + "]");
  }
  if (arc.weight < 1) {
    throw std::invalid_argument("arc [" + arc.id + "] has weight " + std::to_string(arc.weight) +
                                " (expected >= 1)");
  }
  if (arc.kind == ArcKind::kInhibitor && arc.direction != ArcDirection::kPlaceToTransition) {
    throw std::invalid_argument("inhibitor arc [" + arc.id +
                                "] points from a transition to a place");
  }
  if (arc.id.empty()) {
    int n = num_arcs();
    do {
      arc.id = "arc" + std::to_string(n++);
    } while (ids_.count(arc.id) != 0);
  }
  ClaimId(arc.id);
  const ArcId id(num_arcs());
  place_arcs_[static_cast<std::size_t>(arc.place.value())].push_back(id);
  transition_arcs_[static_cast<std::size_t>(arc.transition.value())].push_back(id);
  arcs_.push_back(std::move(arc));
  return id;
}

ArcId PetriNet::AddArc(PlaceId from, TransitionId to, int weight) {
  Arc arc;
  arc.place = from;
  arc.transition = to;
  arc.direction = ArcDirection::kPlaceToTransition;
  arc.weight = weight;
  return AddArc(std::move(arc));
}

ArcId PetriNet::AddArc(TransitionId from, PlaceId to, int weight) {
  Arc arc;
  arc.place = to;
  arc.transition = from;
  arc.direction = ArcDirection::kTransitionToPlace;
  arc.weight = weight;
  return AddArc(std::move(arc));
}

ArcId PetriNet::AddInhibitorArc(PlaceId from, TransitionId to, int weight) {
  Arc arc;
  arc.place = from;
  arc.transition = to;
  arc.kind = ArcKind::kInhibitor;
  arc.weight = weight;
  return AddArc(std::move(arc));
}

std::optional<PlaceId> PetriNet::FindPlace(std::string_view key) const {
  const auto it = place_by_id_.find(std::string(key));
  if (it != place_by_id_.end()) return PlaceId(it->second);
  for (int i = 0; i < num_places(); ++i) {
    if (places_[static_cast<std::size_t>(i)].name == key) return PlaceId(i);
  }
  return std::nullopt;
}

std::optional<TransitionId> PetriNet::FindTransition(std::string_view key) const {
  const auto it = transition_by_id_.find(std::string(key));
  if (it != transition_by_id_.end()) return TransitionId(it->second);
  for (int i = 0; i < num_transitions(); ++i) {
    if (transitions_[static_cast<std::size_t>(i)].name == key) return TransitionId(i);
  }
  return std::nullopt;
}

PlaceId PetriNet::GetPlace(std::string_view key) const {
  if (const auto p = FindPlace(key)) return *p;
  throw std::out_of_range("no place [" + std::string(key) + "] in net [" + name() + "]");
}

TransitionId PetriNet::GetTransition(std::string_view key) const {
  if (const auto t = FindTransition(key)) return *t;
  throw std::out_of_range("no transition [" + std::string(key) + "] in net [" + name() + "]");
}

Marking PetriNet::initial_marking() const {
  Marking m(num_places());
  for (int i = 0; i < num_places(); ++i) {
    m[PlaceId(i)] = places_[static_cast<std::size_t>(i)].initial_tokens;
  }
  return m;
}

std::string FormatMarking(const PetriNet& net, const Marking& marking) {
  std::string out;
  for (int i = 0; i < net.num_places(); ++i) {
    const int k = marking[PlaceId(i)];
    if (k == 0) continue;
    if (!out.empty()) out += ' ';
    out += net.place(PlaceId(i)).name;
    if (k != 1) out += '=' + std::to_string(k);
  }
  return out.empty() ? std::string("-") : out;
}

}  // namespace petrel::cortex
