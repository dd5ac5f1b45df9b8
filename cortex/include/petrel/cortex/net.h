#pragma once
/// @file
/// PetriNet: places, transitions and arcs with their PNML ids, labels and
/// drawing, as read from a file or built in code. The executor and the
/// analyses compile it into flat tables; this class is the editable model.

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "petrel/cortex/arc.h"
#include "petrel/cortex/ids.h"
#include "petrel/cortex/marking.h"
#include "petrel/cortex/place.h"
#include "petrel/cortex/transition.h"

namespace petrel::cortex {

/// An ISO/IEC 15909-2 page (nets may spread over several, possibly nested).
struct Page {
  std::string id;
  std::string name;
  std::string parent_id;  ///< empty for a top-level page
  int source_line = 0;
};

/// A place/transition net with the thesis' label conventions.
///
/// Invariants kept by the Add* functions: ids are unique among places,
/// transitions and arcs; every place's and transition's kind agrees with its
/// label; every arc joins a place and a transition of this net. Whether the
/// net is well formed for execution (predicate twins, GOAL_* inputs, ...) is
/// checked by ValidateNet(), not here, so a reader can report every problem.
class PetriNet {
 public:
  PetriNet() = default;
  explicit PetriNet(std::string id) : id_(std::move(id)) {}

  const std::string& id() const { return id_; }
  void set_id(std::string id) { id_ = std::move(id); }
  /// The net's label (the file stem or the id when the file has none).
  const std::string& name() const { return name_.empty() ? id_ : name_; }
  void set_name(std::string name) { name_ = std::move(name); }
  /// The ISO net type URL or PIPE2's "P/T net", as read (empty for nets built in code).
  const std::string& type() const { return type_; }
  void set_type(std::string type) { type_ = std::move(type); }

  //---- building ----

  /// Adds @p page. @throws std::invalid_argument if its id is empty or taken.
  void AddPage(Page page);
  /// Adds @p place; its kind and base name are set from its label. An empty
  /// id is taken from the name and an empty name from the id.
  /// @throws std::invalid_argument if both are empty, the id is taken, or
  /// initial_tokens or capacity is negative.
  PlaceId AddPlace(Place place);
  /// Adds a place with id and label @p name.
  PlaceId AddPlace(std::string name, int initial_tokens = 0);
  /// Adds @p transition; its kind (and event name) are set from its label.
  /// @throws std::invalid_argument if both id and name are empty or the id is taken.
  TransitionId AddTransition(Transition transition);
  /// Adds an immediate-weight-1 transition with id and label @p name.
  TransitionId AddTransition(std::string name);
  /// Adds @p arc; an empty id is replaced by a fresh one.
  /// @throws std::out_of_range if its place or transition is not in this net.
  /// @throws std::invalid_argument if weight < 1, the id is taken, or an
  /// inhibitor arc points from a transition to a place.
  ArcId AddArc(Arc arc);
  /// Adds a normal arc @p from -> @p to of multiplicity @p weight.
  ArcId AddArc(PlaceId from, TransitionId to, int weight = 1);
  ArcId AddArc(TransitionId from, PlaceId to, int weight = 1);
  /// Adds an inhibitor arc: @p to is disabled while @p from holds >= @p weight tokens.
  ArcId AddInhibitorArc(PlaceId from, TransitionId to, int weight = 1);
  /// Gives place @p p the label @p name; its kind, base name and arguments
  /// follow the new label (as AddPlace() sets them). @throws
  /// std::invalid_argument for an empty label.
  void RenamePlace(PlaceId p, std::string name);

  //---- reading ----

  int num_places() const { return static_cast<int>(places_.size()); }
  int num_transitions() const { return static_cast<int>(transitions_.size()); }
  int num_arcs() const { return static_cast<int>(arcs_.size()); }
  /// @pre @p p is a place of this net (as are the ids below).
  const Place& place(PlaceId p) const { return places_[static_cast<std::size_t>(p.value())]; }
  const Transition& transition(TransitionId t) const {
    return transitions_[static_cast<std::size_t>(t.value())];
  }
  const Arc& arc(ArcId a) const { return arcs_[static_cast<std::size_t>(a.value())]; }
  const std::vector<Place>& places() const { return places_; }
  const std::vector<Transition>& transitions() const { return transitions_; }
  const std::vector<Arc>& arcs() const { return arcs_; }
  const std::vector<Page>& pages() const { return pages_; }

  /// The arcs touching @p t (inputs, outputs and inhibitors), in insertion order.
  const std::vector<ArcId>& arcs_of(TransitionId t) const {
    return transition_arcs_[static_cast<std::size_t>(t.value())];
  }
  /// The arcs touching @p p, in insertion order.
  const std::vector<ArcId>& arcs_of(PlaceId p) const {
    return place_arcs_[static_cast<std::size_t>(p.value())];
  }

  /// The place with id @p key, else the first place labelled @p key.
  std::optional<PlaceId> FindPlace(std::string_view key) const;
  /// The transition with id @p key, else the first transition labelled @p key.
  std::optional<TransitionId> FindTransition(std::string_view key) const;
  /// The place with id @p key, else the first place labelled @p key.
  /// @throws std::out_of_range naming @p key if there is none.
  PlaceId GetPlace(std::string_view key) const;
  /// @throws std::out_of_range naming @p key if there is none.
  TransitionId GetTransition(std::string_view key) const;

  /// The marking the net starts from.
  Marking initial_marking() const;

 private:
  void ClaimId(const std::string& id);

  std::string id_;
  std::string name_;
  std::string type_;
  std::vector<Page> pages_;
  std::vector<Place> places_;
  std::vector<Transition> transitions_;
  std::vector<Arc> arcs_;
  std::vector<std::vector<ArcId>> transition_arcs_;
  std::vector<std::vector<ArcId>> place_arcs_;
  std::unordered_map<std::string, int> ids_;  // every id in use -> unused
  std::unordered_map<std::string, int> place_by_id_;
  std::unordered_map<std::string, int> transition_by_id_;
};

/// The marked places of @p marking, in place order, as "name" or "name=k"
/// for k > 1, separated by single spaces ("-" when nothing is marked).
/// @pre @p marking belongs to @p net.
std::string FormatMarking(const PetriNet& net, const Marking& marking);

}  // namespace petrel::cortex
