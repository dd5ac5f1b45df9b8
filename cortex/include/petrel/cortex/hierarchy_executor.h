#pragma once
/// @file
/// HierarchyExecutor: runs a robot's Hierarchy tick by tick, the three levels
/// of the thesis (3.1.2) with the rules made precise in docs/cortex.md.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "petrel/cortex/action_registry.h"
#include "petrel/cortex/hierarchy.h"
#include "petrel/cortex/marking.h"
#include "petrel/cortex/net_executor.h"
#include "petrel/cortex/net_observer.h"
#include "petrel/cortex/predicate_registry.h"
#include "petrel/cortex/time.h"

namespace petrel::cortex {

/// Runs a Hierarchy.
///
/// One Tick() goes down the tree from the root: for each running net, (1) set
/// its predicate pairs (each predicate evaluated at most once per tick),
/// (2) fire to quiescence (NetExecutor rules; the outcome a macro child
/// reached by the end of the previous tick enables its GOAL_* transitions),
/// (3) start the children whose places gained a token (nets from their
/// initial marking, primitive actions with Start()), stop those whose places
/// lost it (recursively, actions with Stop()), restart those that lost and
/// regained it, then Step() every running primitive action of that net, and
/// go on with its running child nets in place order. A livelocked net stops
/// with everything below it; the rest of the tree goes on.
///
/// Every net instance and action object is created by the constructor: a
/// tick allocates nothing (observers and actions aside). Not thread-safe:
/// tick, raise events and read its state from one thread.
class HierarchyExecutor {
 public:
  /// Creates every net instance and one action object per `action.` place of
  /// every behaviour net instance, with the arguments its place gives.
  /// @throws std::invalid_argument if a predicate or action @p hierarchy
  /// names is not registered or an action place's arguments do not fit its
  /// manifest (load it with the same registries to get all of them listed
  /// with file and line instead).
  HierarchyExecutor(const Hierarchy& hierarchy, const PredicateRegistry& predicates,
                    const ActionRegistry& actions, ExecutorOptions options = {});
  /// Stops every running action.
  ~HierarchyExecutor();
  HierarchyExecutor(const HierarchyExecutor&) = delete;
  HierarchyExecutor& operator=(const HierarchyExecutor&) = delete;

  const Hierarchy& hierarchy() const { return hierarchy_; }

  /// Runs one tick at time @p now. The first tick starts the root net.
  /// Exceptions from predicates and actions propagate; the tick is then
  /// unfinished and Stop() should be called before ticking again.
  void Tick(Duration now);
  /// Stops every running net and action; the next Tick() starts afresh.
  void Stop();
  /// Ticks run so far.
  std::uint64_t tick() const { return tick_; }

  /// Raises event @p name in every running net with an `event.<name>`
  /// transition, for their next tick; returns how many nets got it.
  int RaiseEvent(std::string_view name);

  //---- introspection ----

  /// Whether node @p node (index into hierarchy()) is running.
  bool IsRunning(int node) const;
  /// The node at @p path, or -1.
  int FindNode(std::string_view path) const;
  /// The running nodes, in tree order.
  std::vector<int> RunningNodes() const;
  /// The marking of node @p node (its initial marking when not running).
  const Marking& marking(int node) const;
  NetStatus status(int node) const;
  /// The primitive actions running now, as "net path:action name", in tree order.
  std::vector<std::string> RunningActions() const;
  /// One running primitive action; the views stay valid as long as the executor.
  struct ActionRef {
    int node;                   ///< the behaviour net instance running it
    std::string_view net_path;  ///< its path
    std::string_view name;      ///< the action's registered name
  };
  /// The running primitive actions, in tree order, into @p out (cleared first;
  /// no allocation once @p out has grown).
  void CollectRunningActions(std::vector<ActionRef>* out) const;

  /// Observes every net of the hierarchy. @pre @p observer outlives the handle.
  [[nodiscard]] Subscription Subscribe(NetObserver& observer);

 private:
  class Impl;
  Hierarchy hierarchy_;
  std::uint64_t tick_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::cortex
