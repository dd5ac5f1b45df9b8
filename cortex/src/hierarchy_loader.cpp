#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "hierarchy_data.h"
#include "petrel/cortex/hierarchy.h"
#include "petrel/cortex/level_prefixes.h"

namespace petrel::cortex {
namespace {

using internal::ChildBinding;
using internal::CompiledNet;
using internal::HierarchyData;
using internal::HierarchyNodeData;

// A net read and compiled once, however many instances the tree holds.
struct LoadedNet {
  std::string file;
  std::shared_ptr<const PetriNet> net;
  std::shared_ptr<const CompiledNet> compiled;
  bool failed = false;
};

// Where a name is referenced, for messages.
struct Reference {
  std::string file;
  int line = 0;
};

class TreeBuilder {
 public:
  TreeBuilder(const NetLibrary& library, const PredicateRegistry* predicates,
              const ActionRegistry* actions)
      : library_(library), predicates_(predicates), actions_(actions) {}

  std::shared_ptr<HierarchyData> Build(const std::string& root, Level level) {
    data_ = std::make_shared<HierarchyData>();
    Expand(root, level, -1, PlaceId(), false, Reference{"(root)", 0}, {});
    for (const auto& [name, index] : predicate_index_) data_->predicates.push_back(name);
    for (const auto& [name, index] : action_index_) data_->actions.push_back(name);
    // Indices were handed out in order of first use; renumber to sorted order.
    std::vector<int> predicate_rank(predicate_index_.size());
    int r = 0;
    for (const auto& [name, index] : predicate_index_)
      predicate_rank[static_cast<std::size_t>(index)] = r++;
    std::vector<int> action_rank(action_index_.size());
    r = 0;
    for (const auto& [name, index] : action_index_)
      action_rank[static_cast<std::size_t>(index)] = r++;
    for (HierarchyNodeData& node : data_->nodes) {
      for (int& p : node.predicates) p = predicate_rank[static_cast<std::size_t>(p)];
      for (ChildBinding& c : node.children) {
        if (c.kind == ChildBinding::Kind::kAction)
          c.action = action_rank[static_cast<std::size_t>(c.action)];
      }
    }
    if (!errors_.empty()) throw LoadError(std::move(errors_));
    return data_;
  }

 private:
  void Missing(const std::string& kind, const std::string& name, const Reference& where,
               const std::string& expected) {
    if (!reported_.insert(kind + "\n" + name).second) return;
    errors_.push_back(
        MakeError(where.file, where.line, kind + " [" + name + "] not found", expected));
  }

  LoadedNet* Get(const std::string& name) {
    auto it = nets_.find(name);
    if (it != nets_.end()) return &it->second;
    LoadedNet loaded;
    try {
      std::optional<PnmlDocument> doc = library_.Load(name);
      if (!doc) return nullptr;
      loaded.file = doc->file;
      for (Diagnostic& w : doc->warnings) data_->warnings.push_back(std::move(w));
      auto net = std::make_shared<PetriNet>(std::move(doc->net));
      if (net->name() != name) net->set_name(name);
      loaded.net = net;
      loaded.compiled = internal::CompileNet(net, loaded.file);
    } catch (const LoadError& e) {
      errors_.insert(errors_.end(), e.diagnostics().begin(), e.diagnostics().end());
      loaded.failed = true;
    }
    return &nets_.emplace(name, std::move(loaded)).first->second;
  }

  int IndexOf(std::map<std::string, int>* table, const std::string& name) {
    return table->emplace(name, static_cast<int>(table->size())).first->second;
  }

  void Expand(const std::string& name, Level level, int parent, PlaceId parent_place, bool is_macro,
              const Reference& where, std::vector<std::pair<std::string, Level>> ancestors) {
    const std::string kind = is_macro ? "macro"
                             : parent < 0
                                 ? "root net"
                                 : std::string(ActionPlaceMeaning(
                                       data_->nodes[static_cast<std::size_t>(parent)].info.level));
    for (const auto& [n, l] : ancestors) {
      if (n == name && l == level) {
        std::string cycle;
        for (const auto& a : ancestors) cycle += a.first + " -> ";
        errors_.push_back(MakeError(where.file, where.line, "macro cycle: " + cycle + name,
                                    "macros that do not run themselves"));
        return;
      }
    }
    LoadedNet* loaded = Get(name);
    if (loaded == nullptr) {
      Missing(kind, name, where, library_.WhereLooked(name));
      return;
    }
    if (loaded->failed) return;
    if (is_macro && (loaded->compiled->goal_reached_place < 0 ||
                     loaded->compiled->goal_not_reached_place < 0)) {
      const std::string place =
          loaded->compiled->goal_reached_place < 0 ? "GOAL_REACHED" : "GOAL_NOT_REACHED";
      if (reported_.insert("macro-goal\n" + name).second) {
        errors_.push_back(MakeError(loaded->file, 0,
                                    "macro net [" + name + "] has no " + place + " place",
                                    "a macro net ending in GOAL_REACHED and GOAL_NOT_REACHED"));
      }
      return;
    }
    if (static_cast<int>(data_->nodes.size()) >= HierarchyLoader::kMaxNodes) {
      if (reported_.insert("too-many\n").second) {
        errors_.push_back(MakeError(where.file, where.line,
                                    "the hierarchy has more than " +
                                        std::to_string(HierarchyLoader::kMaxNodes) +
                                        " net instances",
                                    "fewer nested macros"));
      }
      return;
    }
    const int index = static_cast<int>(data_->nodes.size());
    {
      HierarchyNodeData node;
      node.net = loaded->compiled;
      node.is_macro = is_macro;
      std::string path = name;
      if (parent >= 0) {
        const HierarchyNodeData& p = data_->nodes[static_cast<std::size_t>(parent)];
        // Two places running the same net get their place id in the path.
        int same = 0;
        for (const auto& slot : p.net->children) {
          if (p.net->net->place(PlaceId(slot.place)).base_name == name) ++same;
        }
        path = p.info.path + "/" + name;
        if (same > 1) path += "#" + p.net->net->place(parent_place).id;
      }
      node.info =
          Hierarchy::Node{path, name, level, loaded->file, parent, parent_place, loaded->net.get()};
      data_->nodes.push_back(std::move(node));
    }
    const CompiledNet& net = *loaded->compiled;
    const std::string file = loaded->file;
    std::vector<int> predicates;
    for (const CompiledNet::PredicatePair& pair : net.predicates) {
      predicates.push_back(IndexOf(&predicate_index_, pair.name));
      if (predicates_ != nullptr && !predicates_->Contains(pair.name)) {
        Missing("predicate", pair.name,
                Reference{file, net.net->place(PlaceId(pair.positive)).source_line},
                "a predicate registered in the PredicateRegistry");
      }
    }
    data_->nodes[static_cast<std::size_t>(index)].predicates = std::move(predicates);
    ancestors.emplace_back(name, level);
    std::vector<ChildBinding> children(net.children.size());
    const bool prefixed = UsesLevelPrefixes(*net.net);
    for (std::size_t slot = 0; slot < net.children.size(); ++slot) {
      const PlaceId place(net.children[slot].place);
      const Place& p = net.net->place(place);
      const Reference at{file, p.source_line};
      if ((p.kind == PlaceKind::kRole || p.kind == PlaceKind::kBehavior) &&
          p.kind != ChildPlaceKind(level)) {
        errors_.push_back(MakeError(
            file, p.source_line,
            "place " + p.id + " '" + p.name + "' runs a " + std::string(PlaceKindName(p.kind)) +
                " from a " + std::string(LevelName(level)) + " net",
            "role.<Name> places in team_organizer nets, behavior.<Name> in "
            "behavior_coordinator nets (action.<Name> for primitive actions, at any level)"));
        continue;
      }
      // A primitive action: an action place of a behaviour net, of a net in
      // the prefixes' convention (the team's tactics stop a robot with
      // action.Stop), or of an old-convention net above that names no net. An
      // action place of an old-convention net above that names a net is its
      // role or behaviour place; without an action registry to check against,
      // one that names nothing is reported as a missing net.
      const bool primitive =
          p.kind == PlaceKind::kAction && (level == Level::kBehaviorExecutor || prefixed ||
                                           (actions_ != nullptr && Get(p.base_name) == nullptr));
      if (primitive) {
        children[slot].kind = ChildBinding::Kind::kAction;
        children[slot].action = IndexOf(&action_index_, p.base_name);
        children[slot].args = ParseArgList(p.arguments);  // the syntax was checked with the net
        const ActionManifest* manifest = actions_ ? actions_->Find(p.base_name) : nullptr;
        if (actions_ != nullptr && manifest == nullptr) {
          Missing("action", p.base_name, at,
                  level == Level::kBehaviorExecutor
                      ? "an action registered in the ActionRegistry"
                      : "an action registered in the ActionRegistry, or a net of that name "
                        "(the old convention's " +
                            std::string(ActionPlaceMeaning(level)) +
                            " place): " + library_.WhereLooked(p.base_name));
        } else if (manifest != nullptr && !manifest->takes_any_arguments) {
          try {
            (void)BindArgs(manifest->args, children[slot].args);
          } catch (const std::invalid_argument& e) {
            errors_.push_back(MakeError(
                file, p.source_line,
                "place " + p.id + " '" + p.name + "': action [" + p.base_name + "]: " + e.what(),
                "the arguments [" + p.base_name + "] takes: " + DescribeArgs(manifest->args)));
          }
        }
        continue;
      }
      if (!p.arguments.empty()) {
        errors_.push_back(
            MakeError(file, p.source_line,
                      "place " + p.id + " '" + p.name + "' runs the net [" + p.base_name +
                          "] and gives it arguments",
                      "arguments on the action places of behaviour nets (primitive actions) only"));
      }
      const bool macro = p.kind == PlaceKind::kMacro;
      const Level child_level = macro ? level : static_cast<Level>(static_cast<int>(level) + 1);
      children[slot].kind = ChildBinding::Kind::kNet;
      children[slot].node = static_cast<int>(data_->nodes.size());
      const std::size_t before = data_->nodes.size();
      Expand(p.base_name, child_level, index, place, macro, at, ancestors);
      if (data_->nodes.size() == before) children[slot].node = -1;  // reported
    }
    data_->nodes[static_cast<std::size_t>(index)].children = std::move(children);
  }

  const NetLibrary& library_;
  const PredicateRegistry* predicates_;
  const ActionRegistry* actions_;
  std::shared_ptr<HierarchyData> data_;
  std::map<std::string, LoadedNet> nets_;
  std::map<std::string, int> predicate_index_;
  std::map<std::string, int> action_index_;
  std::set<std::string> reported_;
  std::vector<Diagnostic> errors_;
};

}  // namespace

Hierarchy::Hierarchy(std::shared_ptr<const internal::HierarchyData> data)
    : data_(std::move(data)) {}

int Hierarchy::num_nodes() const {
  return static_cast<int>(data_->nodes.size());
}

const Hierarchy::Node& Hierarchy::node(int i) const {
  return data_->nodes[static_cast<std::size_t>(i)].info;
}

const std::vector<std::string>& Hierarchy::predicates() const {
  return data_->predicates;
}

const std::vector<std::string>& Hierarchy::actions() const {
  return data_->actions;
}

const std::vector<Diagnostic>& Hierarchy::warnings() const {
  return data_->warnings;
}

HierarchyLoader::HierarchyLoader(const NetLibrary& library, const PredicateRegistry* predicates,
                                 const ActionRegistry* actions)
    : library_(library), predicates_(predicates), actions_(actions) {}

Hierarchy HierarchyLoader::Load(const std::string& root, Level level) const {
  TreeBuilder builder(library_, predicates_, actions_);
  return Hierarchy(builder.Build(root, level));
}

Hierarchy HierarchyLoader::LoadManifest(const HierarchyManifest& manifest,
                                        const PredicateRegistry* predicates,
                                        const ActionRegistry* actions) {
  const DirectoryNetLibrary library(manifest.net_directories, manifest.files);
  return HierarchyLoader(library, predicates, actions).Load(manifest.root, manifest.root_level);
}

}  // namespace petrel::cortex
