#include "petrel/cortex/analysis/net_composition.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

namespace petrel::cortex {
namespace {

// A place that runs a model: an action place, or a role or behaviour place
// of the new convention.
bool RunsAModel(PlaceKind kind) {
  return kind == PlaceKind::kAction || kind == PlaceKind::kRole || kind == PlaceKind::kBehavior;
}

// What binds a model to its places: the label with `role.` or `behavior.`
// read as `action.`, so nets of the old and the new convention compose.
std::string BindingLabel(const std::string& label) {
  for (const char* prefix : {"role.", "behavior."}) {
    const std::string p = prefix;
    if (label.rfind(p, 0) == 0) return "action." + label.substr(p.size());
  }
  return label;
}

// The action (role, behaviour) place of @p net used only as a running
// condition, if any: every transition touching it takes and gives back the
// same tokens.
std::vector<PlaceId> RunningConditions(const PetriNet& net) {
  std::vector<PlaceId> out;
  for (int p = 0; p < net.num_places(); ++p) {
    const Place& place = net.place(PlaceId(p));
    if (!RunsAModel(place.kind) || net.arcs_of(PlaceId(p)).empty()) continue;
    std::map<int, std::pair<int, int>> flow;  // transition -> (taken, given)
    bool read_only = true;
    for (ArcId a : net.arcs_of(PlaceId(p))) {
      const Arc& arc = net.arc(a);
      if (arc.kind == ArcKind::kInhibitor) {
        read_only = false;
        break;
      }
      auto& f = flow[arc.transition.value()];
      (arc.direction == ArcDirection::kPlaceToTransition ? f.first : f.second) += arc.weight;
    }
    for (const auto& [t, f] : flow) read_only = read_only && f.first == f.second && f.first > 0;
    if (read_only) out.push_back(PlaceId(p));
  }
  return out;
}

std::string Stem(const std::string& file, const std::string& fallback) {
  std::string s = file.substr(file.find_last_of('/') + 1);
  const auto dot = s.rfind('.');
  if (dot != std::string::npos && dot > 0) s = s.substr(0, dot);
  if (s.empty()) s = fallback;
  for (char& c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  }
  return s;
}

std::string PairTwin(const std::string& label) {
  // predicate.X <-> predicate.NOT_X
  const std::string prefix = "predicate.";
  const std::string rest = label.substr(prefix.size());
  return rest.rfind("NOT_", 0) == 0 ? prefix + rest.substr(4) : prefix + "NOT_" + rest;
}

class Composer {
 public:
  explicit Composer(ComposedNet* out) : out_(out) {}

  void Instantiate(int input, const std::string& name, std::optional<PlaceId> running,
                   PlaceId owner) {
    const PetriNet& net = out_->inputs[static_cast<std::size_t>(input)].net;
    NetInstance inst;
    inst.name = name;
    inst.file = out_->inputs[static_cast<std::size_t>(input)].file;
    if (running) inst.action = net.place(*running).base_name;
    inst.bound_to = owner;
    const int index = static_cast<int>(out_->instances.size());
    for (int p = 0; p < net.num_places(); ++p) {
      const Place& place = net.place(PlaceId(p));
      if (IsPredicatePlace(place.kind)) {
        inst.places.push_back(MergedPredicate(place, input));
        continue;
      }
      if (running && *running == PlaceId(p) && owner.is_valid()) {
        inst.places.push_back(owner);
        continue;
      }
      Place copy = place;
      copy.id = name + "." + place.id;
      copy.page_id.clear();
      inst.places.push_back(AddPlace(std::move(copy), index));
    }
    for (int t = 0; t < net.num_transitions(); ++t) {
      Transition copy = net.transition(TransitionId(t));
      copy.id = name + "." + copy.id;
      copy.page_id.clear();
      if (copy.timed) {
        // The rate was parsed against the input net; parse it again here.
        copy.rate = RateExpression::Parse(
            copy.rate.text(), [&](std::string_view key) -> std::optional<PlaceId> {
              const auto own = net.FindPlace(key);
              if (!own) return std::nullopt;
              return inst.places[static_cast<std::size_t>(own->value())];
            });
      }
      inst.transitions.push_back(TransitionId(static_cast<int>(transitions_.size())));
      transitions_.push_back(std::move(copy));
      out_->transition_instance.push_back(index);
    }
    for (const Arc& arc : net.arcs()) {
      Arc copy = arc;
      copy.id = name + "." + arc.id;
      copy.page_id.clear();
      copy.place = inst.places[static_cast<std::size_t>(arc.place.value())];
      copy.transition = inst.transitions[static_cast<std::size_t>(arc.transition.value())];
      arcs_.push_back(std::move(copy));
    }
    out_->instances.push_back(std::move(inst));
    out_->instance_input.push_back(input);
  }

  // Gives every predicate pair exactly one token (true if any input marks X),
  // then builds the net.
  void Finish() {
    for (const auto& [label, place] : merged_) {
      Place& x = places_[static_cast<std::size_t>(place.value())];
      const auto twin = merged_.find(PairTwin(label));
      if (twin == merged_.end()) {
        x.initial_tokens = marked_max_[label];
      } else if (label.rfind("predicate.NOT_", 0) != 0) {
        const bool truth = marked_max_[label] > 0;
        x.initial_tokens = truth ? 1 : 0;
        places_[static_cast<std::size_t>(twin->second.value())].initial_tokens = truth ? 0 : 1;
      }
    }
    for (Place& p : places_) out_->net.AddPlace(std::move(p));
    for (Transition& t : transitions_) out_->net.AddTransition(std::move(t));
    for (Arc& a : arcs_) out_->net.AddArc(std::move(a));
  }

  const std::string& Label(PlaceId p) const {
    return places_[static_cast<std::size_t>(p.value())].name;
  }
  const std::string& Id(PlaceId p) const { return places_[static_cast<std::size_t>(p.value())].id; }

 private:
  PlaceId AddPlace(Place place, int instance) {
    places_.push_back(std::move(place));
    out_->place_instance.push_back(instance);
    return PlaceId(static_cast<int>(places_.size()) - 1);
  }

  PlaceId MergedPredicate(const Place& place, int input) {
    const PetriNet& net = out_->inputs[static_cast<std::size_t>(input)].net;
    marked_max_[place.name] = std::max(marked_max_[place.name], place.initial_tokens);
    if (place.initial_tokens > 0 && place.kind == PlaceKind::kPredicate) {
      for (const Place& other : net.places()) {
        if (other.name == PairTwin(place.name) && other.initial_tokens > 0) {
          throw std::invalid_argument(out_->inputs[static_cast<std::size_t>(input)].file +
                                      ": both " + place.name + " and " + other.name +
                                      " are marked (a predicate is either true or false)");
        }
      }
    }
    const auto found = merged_.find(place.name);
    if (found != merged_.end()) return found->second;
    Place copy = place;
    copy.id = place.name;
    copy.page_id.clear();
    copy.initial_tokens = 0;
    const PlaceId id = AddPlace(std::move(copy), -1);
    merged_.emplace(place.name, id);
    return id;
  }

  ComposedNet* out_;
  std::map<std::string, PlaceId> merged_;
  std::map<std::string, int> marked_max_;
  std::vector<Place> places_;
  std::vector<Transition> transitions_;
  std::vector<Arc> arcs_;
};

}  // namespace

std::string ComposedNet::QualifiedName(PlaceId p) const {
  const int i = place_instance[static_cast<std::size_t>(p.value())];
  const std::string& label = net.place(p).name;
  return i < 0 ? label : instances[static_cast<std::size_t>(i)].name + ":" + label;
}

std::string ComposedNet::QualifiedName(TransitionId t) const {
  const int i = transition_instance[static_cast<std::size_t>(t.value())];
  return instances[static_cast<std::size_t>(i)].name + ":" + net.transition(t).name;
}

namespace {

template <class Id, class Items, class Qualify>
Id FindByName(const Items& items, std::string_view name, const std::vector<NetInstance>& instances,
              const std::vector<int>& instance_of, const char* what, Qualify qualify,
              const std::vector<std::string>& fallbacks) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].id == name) return Id(static_cast<int>(i));
  }
  const auto colon = name.find(':');
  std::vector<Id> found;
  if (colon != std::string_view::npos) {
    const std::string_view inst = name.substr(0, colon);
    const std::string_view label = name.substr(colon + 1);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const int k = instance_of[i];
      const bool in_instance = k >= 0 && instances[static_cast<std::size_t>(k)].name == inst;
      if (items[i].name == label && (in_instance || k < 0))
        found.push_back(Id(static_cast<int>(i)));
    }
  } else {
    std::vector<std::string> labels{std::string(name)};
    for (const std::string& prefix : fallbacks) labels.push_back(prefix + std::string(name));
    for (const std::string& label : labels) {
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (items[i].name == label) found.push_back(Id(static_cast<int>(i)));
      }
      if (!found.empty()) break;
    }
  }
  if (found.size() == 1) return found.front();
  if (found.empty()) {
    throw std::invalid_argument("no " + std::string(what) + " named '" + std::string(name) + "'");
  }
  std::string list;
  for (std::size_t i = 0; i < found.size() && i < 8; ++i) {
    list += (i > 0 ? ", " : "") + qualify(found[i]);
  }
  throw std::invalid_argument(std::string(what) + " name '" + std::string(name) +
                              "' is ambiguous: " + list + (found.size() > 8 ? ", ..." : "") +
                              " (write instance:label)");
}

}  // namespace

PlaceId ComposedNet::FindPlace(std::string_view name) const {
  return FindByName<PlaceId>(net.places(), name, instances, place_instance, "place",
                             [this](PlaceId p) { return QualifiedName(p); },
                             {"predicate.", "action.", "role.", "behavior."});
}

TransitionId ComposedNet::FindTransition(std::string_view name) const {
  return FindByName<TransitionId>(net.transitions(), name, instances, transition_instance,
                                  "transition", [this](TransitionId t) { return QualifiedName(t); },
                                  {});
}

RateExpression ComposedNet::ParseRate(TransitionId t, std::string_view text) const {
  const int k = transition_instance[static_cast<std::size_t>(t.value())];
  const NetInstance& inst = instances[static_cast<std::size_t>(k)];
  const PetriNet& source =
      inputs[static_cast<std::size_t>(instance_input[static_cast<std::size_t>(k)])].net;
  return RateExpression::Parse(text, [&](std::string_view name) -> std::optional<PlaceId> {
    if (const auto own = source.FindPlace(name)) {
      return inst.places[static_cast<std::size_t>(own->value())];
    }
    try {
      return FindPlace(name);
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
  });
}

namespace {

PetriNet Rebuild(const PetriNet& net, std::vector<Transition> transitions) {
  PetriNet out(net.id());
  out.set_name(net.name());
  out.set_type(net.type());
  for (const Place& p : net.places()) out.AddPlace(p);
  for (Transition& t : transitions) out.AddTransition(std::move(t));
  for (const Arc& a : net.arcs()) out.AddArc(a);
  return out;
}

}  // namespace

void ComposedNet::SetRate(TransitionId t, RateExpression rate) {
  std::vector<Transition> transitions = net.transitions();
  transitions[static_cast<std::size_t>(t.value())].timed = true;
  transitions[static_cast<std::size_t>(t.value())].rate = std::move(rate);
  net = Rebuild(net, std::move(transitions));
}

void ComposedNet::SetWeight(TransitionId t, double weight) {
  std::vector<Transition> transitions = net.transitions();
  transitions[static_cast<std::size_t>(t.value())].weight = weight;
  net = Rebuild(net, std::move(transitions));
}

ComposedNet ComposeNets(std::vector<NetSource> inputs) {
  if (inputs.empty()) throw std::invalid_argument("nothing to compose: no nets given");
  ComposedNet out;
  out.inputs = std::move(inputs);
  const int n = static_cast<int>(out.inputs.size());
  out.net = PetriNet(n == 1 ? out.inputs[0].net.id() : "composed");
  out.net.set_name(n == 1 ? out.inputs[0].net.name() : "composed");

  std::vector<std::string> names;
  std::vector<std::optional<PlaceId>> running(static_cast<std::size_t>(n));
  std::set<std::string> taken;
  for (int i = 0; i < n; ++i) {
    const NetSource& doc = out.inputs[static_cast<std::size_t>(i)];
    std::string name = Stem(doc.file, doc.net.id().empty() ? "net" : doc.net.id());
    for (int k = 2; taken.count(name); ++k) name = Stem(doc.file, "net") + "~" + std::to_string(k);
    taken.insert(name);
    names.push_back(name);
    const std::vector<PlaceId> rc = RunningConditions(doc.net);
    std::set<std::string> labels;
    for (PlaceId p : rc) labels.insert(BindingLabel(doc.net.place(p).name));
    if (labels.size() > 1 || rc.size() > 1) {
      std::string list;
      for (PlaceId p : rc) list += (list.empty() ? "" : ", ") + doc.net.place(p).name;
      throw std::invalid_argument(doc.file +
                                  ": reads several action places as running conditions (" + list +
                                  "); an action model runs under one action");
    }
    if (!rc.empty()) running[static_cast<std::size_t>(i)] = rc.front();
  }

  Composer composer(&out);
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    if (running[static_cast<std::size_t>(i)]) continue;
    composer.Instantiate(i, names[static_cast<std::size_t>(i)], std::nullopt, PlaceId());
    done[static_cast<std::size_t>(i)] = 1;
  }
  for (bool progress = true; progress;) {
    progress = false;
    for (int i = 0; i < n; ++i) {
      if (done[static_cast<std::size_t>(i)]) continue;
      const PetriNet& net = out.inputs[static_cast<std::size_t>(i)].net;
      const std::string label = BindingLabel(net.place(*running[static_cast<std::size_t>(i)]).name);
      bool ready = true;
      for (int k = 0; k < n && ready; ++k) {
        if (k == i || done[static_cast<std::size_t>(k)]) continue;
        const PetriNet& other = out.inputs[static_cast<std::size_t>(k)].net;
        for (const Place& p : other.places()) {
          const bool owns =
              BindingLabel(p.name) == label &&
              (!running[static_cast<std::size_t>(k)] ||
               BindingLabel(other.place(*running[static_cast<std::size_t>(k)]).name) != label);
          if (owns) ready = false;
        }
      }
      if (!ready) continue;
      std::vector<PlaceId> owners;
      for (std::size_t k = 0; k < out.instances.size(); ++k) {
        const NetInstance& inst = out.instances[k];
        for (PlaceId p : inst.places) {
          if (BindingLabel(composer.Label(p)) == label && inst.bound_to != p &&
              std::find(owners.begin(), owners.end(), p) == owners.end() &&
              out.place_instance[static_cast<std::size_t>(p.value())] == static_cast<int>(k)) {
            owners.push_back(p);
          }
        }
      }
      const std::string& base = names[static_cast<std::size_t>(i)];
      if (owners.empty()) {
        composer.Instantiate(i, base, running[static_cast<std::size_t>(i)], PlaceId());
      }
      for (PlaceId owner : owners) {
        // One copy per owner place, named after it when there are several.
        composer.Instantiate(i, owners.size() == 1 ? base : base + "@" + composer.Id(owner),
                             running[static_cast<std::size_t>(i)], owner);
      }
      done[static_cast<std::size_t>(i)] = 1;
      progress = true;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (!done[static_cast<std::size_t>(i)]) {
      throw std::invalid_argument(out.inputs[static_cast<std::size_t>(i)].file +
                                  ": action models run under each other in a cycle");
    }
  }
  composer.Finish();
  return out;
}

ComposedNet ComposeFiles(const std::vector<std::string>& paths) {
  std::vector<NetSource> docs;
  PnmlReadOptions options;
  options.validate = false;
  for (const std::string& path : paths) docs.push_back({path, ReadPnmlFile(path, options).net});
  return ComposeNets(std::move(docs));
}

}  // namespace petrel::cortex
