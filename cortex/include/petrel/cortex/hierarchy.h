#pragma once
/// @file
/// A robot's nets resolved into the tree of every net instance that can run,
/// and the loader that builds it and checks that everything it names exists.

#include <memory>
#include <string>
#include <vector>

#include "petrel/cortex/action_registry.h"
#include "petrel/cortex/diagnostic.h"
#include "petrel/cortex/hierarchy_manifest.h"
#include "petrel/cortex/ids.h"
#include "petrel/cortex/level.h"
#include "petrel/cortex/net.h"
#include "petrel/cortex/net_library.h"
#include "petrel/cortex/predicate_registry.h"

namespace petrel::cortex {

namespace internal {
struct HierarchyData;
}  // namespace internal

/// The tree of net instances: the root net, one child per `action.` place
/// above the BehaviorExecutor level (a role or behaviour net one level down)
/// and one per `macro.` place (a net at the same level). Immutable; a
/// HierarchyExecutor runs it. Cheap to copy (shared).
class Hierarchy {
 public:
  /// One net instance of the tree.
  struct Node {
    std::string path;      ///< e.g. "TacticBase/RoleAttacker/TakeFoul"
    std::string net_name;  ///< the net it runs
    Level level;
    std::string file;      ///< where the net was read from
    int parent;            ///< node index, -1 for the root
    PlaceId parent_place;  ///< the `action.`/`macro.` place of the parent that runs it
    const PetriNet* net;
  };

  int num_nodes() const;
  /// @pre 0 <= i < num_nodes(); node 0 is the root, parents come before children.
  const Node& node(int i) const;
  /// Every predicate the nets read (names without prefix), sorted.
  const std::vector<std::string>& predicates() const;
  /// Every primitive action the BehaviorExecutor nets name, sorted.
  const std::vector<std::string>& actions() const;
  /// Loader warnings (structural conflicts), every file's.
  const std::vector<Diagnostic>& warnings() const;

 private:
  friend class HierarchyLoader;
  friend class HierarchyExecutor;
  explicit Hierarchy(std::shared_ptr<const internal::HierarchyData> data);
  std::shared_ptr<const internal::HierarchyData> data_;
};

/// Builds a Hierarchy from a NetLibrary.
class HierarchyLoader {
 public:
  /// Nullable: predicates, actions. When given, every predicate and primitive
  /// action the nets name must be registered there; when null, any name is
  /// accepted (to list a hierarchy's vocabulary, as `pnet run` does).
  /// @pre the arguments outlive the loader.
  HierarchyLoader(const NetLibrary& library, const PredicateRegistry* predicates,
                  const ActionRegistry* actions);

  /// Resolves the tree from net @p root at @p level.
  /// @throws LoadError listing every problem at once: PNML errors in any
  /// file, every missing role, behaviour, macro, predicate and action (each
  /// at the line of the first place naming it), every action place whose
  /// arguments do not fit the action's manifest (an unknown argument, a wrong
  /// type, a required one missing: file, line, place and what it takes),
  /// arguments on places that run nets, macros without GOAL_REACHED or
  /// GOAL_NOT_REACHED places, macro cycles.
  Hierarchy Load(const std::string& root, Level level = Level::kTeamOrganizer) const;

  /// Reads the nets @p manifest points to and loads from its root.
  /// @throws LoadError as Load().
  static Hierarchy LoadManifest(const HierarchyManifest& manifest,
                                const PredicateRegistry* predicates, const ActionRegistry* actions);

  /// Hierarchies larger than this many net instances are refused (a guard
  /// against macros that multiply without bound).
  static constexpr int kMaxNodes = 20000;

 private:
  const NetLibrary& library_;
  const PredicateRegistry* predicates_;
  const ActionRegistry* actions_;
};

}  // namespace petrel::cortex
