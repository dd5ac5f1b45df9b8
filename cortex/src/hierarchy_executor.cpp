#include "petrel/cortex/hierarchy_executor.h"

#include <algorithm>
#include <stdexcept>

#include "hierarchy_data.h"
#include "net_runtime.h"

namespace petrel::cortex {

using internal::ChildBinding;
using internal::HierarchyData;
using internal::HierarchyNodeData;
using internal::NetRuntime;

class HierarchyExecutor::Impl {
 public:
  // What an action sees: its net's events, the tick, the time.
  class Context final : public ActionContext {
   public:
    Context(const Impl* impl, int node, std::string name)
        : impl_(impl), node_(node), name_(std::move(name)) {}
    std::uint64_t tick() const override { return impl_->owner_->tick_; }
    Duration now() const override { return impl_->now_; }
    std::string_view action_name() const override { return name_; }
    std::string_view net_path() const override {
      return impl_->nodes_[static_cast<std::size_t>(node_)].data->info.path;
    }
    std::optional<EventId> FindEvent(std::string_view name) const override {
      const auto& names = impl_->nodes_[static_cast<std::size_t>(node_)].data->net->event_names;
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) return std::nullopt;
      return EventId(static_cast<int>(it - names.begin()));
    }
    void RaiseEvent(EventId event) override {
      const Node& n = impl_->nodes_[static_cast<std::size_t>(node_)];
      if (n.active) n.runtime->RaiseEvent(event.value());
    }

   private:
    const Impl* impl_;
    int node_;
    std::string name_;
  };

  // A predicate pair of a node's net: the hierarchy-wide predicate and its places.
  struct PredicateBinding {
    int predicate;
    std::int32_t positive;
    std::int32_t negative;
  };

  struct Node {
    const HierarchyNodeData* data = nullptr;
    std::unique_ptr<NetRuntime> runtime;
    std::vector<PredicateBinding> predicates;
    int slot_in_parent = -1;
    bool active = false;
    std::vector<int> running_children;                      // child nodes, in slot order
    std::vector<int> running_actions;                       // child slots, in slot order
    std::vector<std::unique_ptr<PrimitiveAction>> actions;  // per child slot (null for nets)
    std::vector<std::unique_ptr<Context>> contexts;         // per child slot (null for nets)
  };

  struct EventTargets {
    std::string name;
    std::vector<std::pair<int, int>> targets;  // (node, event index)
  };

  Impl(HierarchyExecutor* owner, const HierarchyData& data, const PredicateRegistry& predicates,
       const ActionRegistry& actions, const ExecutorOptions& options)
      : owner_(owner) {
    for (const std::string& name : data.predicates) {
      const PredicateFn* fn = predicates.Find(name);
      if (fn == nullptr) throw std::invalid_argument("predicate [" + name + "] is not registered");
      predicate_fns_.push_back(*fn);
    }
    predicate_tick_.assign(data.predicates.size(), 0);
    predicate_value_.assign(data.predicates.size(), 0);
    for (const std::string& name : data.actions) {
      if (!actions.Contains(name)) {
        throw std::invalid_argument("action [" + name + "] is not registered");
      }
    }
    nodes_.resize(data.nodes.size());
    for (std::size_t i = 0; i < data.nodes.size(); ++i) {
      const HierarchyNodeData& d = data.nodes[i];
      Node& n = nodes_[i];
      n.data = &d;
      n.runtime = std::make_unique<NetRuntime>(d.net, options, &observers_, d.info.path);
      for (std::size_t j = 0; j < d.predicates.size(); ++j) {
        const auto& pair = d.net->predicates[j];
        n.predicates.push_back(PredicateBinding{d.predicates[j], pair.positive, pair.negative});
      }
      if (d.info.parent >= 0) {
        const auto& parent_net = *data.nodes[static_cast<std::size_t>(d.info.parent)].net;
        n.slot_in_parent =
            parent_net.child_of_place[static_cast<std::size_t>(d.info.parent_place.value())];
      }
      n.running_children.reserve(d.children.size());
      n.running_actions.reserve(d.children.size());
      n.actions.resize(d.children.size());
      n.contexts.resize(d.children.size());
      for (std::size_t slot = 0; slot < d.children.size(); ++slot) {
        const ChildBinding& b = d.children[slot];
        if (b.kind != ChildBinding::Kind::kAction) continue;
        const std::string& name = data.actions[static_cast<std::size_t>(b.action)];
        n.actions[slot] = actions.Create(name, b.args);
        n.contexts[slot] = std::make_unique<Context>(this, static_cast<int>(i), name);
      }
      for (std::size_t e = 0; e < d.net->event_names.size(); ++e) {
        const std::string& name = d.net->event_names[e];
        auto it = std::find_if(events_.begin(), events_.end(),
                               [&](const EventTargets& t) { return t.name == name; });
        if (it == events_.end()) it = events_.insert(events_.end(), EventTargets{name, {}});
        it->targets.emplace_back(static_cast<int>(i), static_cast<int>(e));
      }
    }
    std::sort(events_.begin(), events_.end(),
              [](const EventTargets& a, const EventTargets& b) { return a.name < b.name; });
  }

  ~Impl() { Stop(); }

  void Tick(Duration now) {
    now_ = now;
    if (!nodes_[0].active) Activate(0);
    Process(0);
  }

  void Stop() {
    if (!nodes_.empty() && nodes_[0].active) Deactivate(0);
  }

  int RaiseEvent(std::string_view name) {
    const auto it =
        std::lower_bound(events_.begin(), events_.end(), name,
                         [](const EventTargets& t, std::string_view n) { return t.name < n; });
    if (it == events_.end() || it->name != name) return 0;
    int count = 0;
    for (const auto& [node, event] : it->targets) {
      Node& n = nodes_[static_cast<std::size_t>(node)];
      if (!n.active || n.runtime->status() != NetStatus::kRunning) continue;
      n.runtime->RaiseEvent(event);
      ++count;
    }
    return count;
  }

  std::vector<Node> nodes_;
  ObserverList observers_;

 private:
  NetEventContext Where(const Node& n) const {
    return NetEventContext{owner_->tick_, now_, n.data->info.path, n.data->info.net};
  }

  // Evaluated at most once per tick, and only for running nets that read it.
  bool Predicate(int id, std::uint64_t tick) {
    const std::size_t i = static_cast<std::size_t>(id);
    if (predicate_tick_[i] != tick) {
      predicate_value_[i] = predicate_fns_[i]() ? 1 : 0;
      predicate_tick_[i] = tick;
    }
    return predicate_value_[i] != 0;
  }

  // Keeps `list` sorted by `key` while inserting.
  template <class Key>
  static void InsertSorted(std::vector<int>* list, int value, Key key) {
    auto it = list->begin();
    while (it != list->end() && key(*it) < key(value)) ++it;
    list->insert(it, value);
  }

  void Activate(int index) {
    Node& n = nodes_[static_cast<std::size_t>(index)];
    n.active = true;
    n.runtime->Reset(owner_->tick_, now_, true);
    const int parent = n.data->info.parent;
    if (parent >= 0) {
      InsertSorted(&nodes_[static_cast<std::size_t>(parent)].running_children, index,
                   [this](int c) { return nodes_[static_cast<std::size_t>(c)].slot_in_parent; });
    }
    if (!observers_.empty()) {
      const NetLifecycleEvent event{Where(n)};
      for (NetObserver* o : observers_.observers()) o->OnNetStarted(event);
    }
  }

  // Stops everything node `index` started, deepest first.
  void StopBelow(int index) {
    Node& n = nodes_[static_cast<std::size_t>(index)];
    while (!n.running_children.empty()) Deactivate(n.running_children.back());
    while (!n.running_actions.empty()) StopAction(index, n.running_actions.back());
  }

  void Deactivate(int index) {
    Node& n = nodes_[static_cast<std::size_t>(index)];
    if (!n.active) return;
    StopBelow(index);
    n.active = false;
    const int parent = n.data->info.parent;
    if (parent >= 0) {
      std::vector<int>& siblings = nodes_[static_cast<std::size_t>(parent)].running_children;
      siblings.erase(std::find(siblings.begin(), siblings.end(), index));
    }
    if (!observers_.empty()) {
      const NetLifecycleEvent event{Where(n)};
      for (NetObserver* o : observers_.observers()) o->OnNetStopped(event);
    }
  }

  void StartAction(int index, int slot) {
    Node& n = nodes_[static_cast<std::size_t>(index)];
    InsertSorted(&n.running_actions, slot, [](int s) { return s; });
    const std::size_t s = static_cast<std::size_t>(slot);
    if (!observers_.empty()) {
      const ActionEvent event{Where(n), n.contexts[s]->action_name(),
                              PlaceId(n.data->net->children[s].place)};
      for (NetObserver* o : observers_.observers()) o->OnActionStarted(event);
    }
    n.actions[s]->Start(*n.contexts[s]);
  }

  void StopAction(int index, int slot) {
    Node& n = nodes_[static_cast<std::size_t>(index)];
    std::vector<int>& running = n.running_actions;
    running.erase(std::find(running.begin(), running.end(), slot));
    const std::size_t s = static_cast<std::size_t>(slot);
    n.actions[s]->Stop(*n.contexts[s]);
    if (!observers_.empty()) {
      const ActionEvent event{Where(n), n.contexts[s]->action_name(),
                              PlaceId(n.data->net->children[s].place)};
      for (NetObserver* o : observers_.observers()) o->OnActionStopped(event);
    }
  }

  void Process(int index) {
    Node& n = nodes_[static_cast<std::size_t>(index)];
    NetRuntime& runtime = *n.runtime;
    if (runtime.status() != NetStatus::kRunning) return;
    const std::uint64_t tick = owner_->tick_;
    // (1) predicates, and how the running macros below have ended so far.
    for (const PredicateBinding& b : n.predicates) {
      runtime.SetPredicatePlaces(b.positive, b.negative, Predicate(b.predicate, tick));
    }
    runtime.NotifyPredicates(tick, now_);
    for (int c : n.running_children) {
      const Node& child = nodes_[static_cast<std::size_t>(c)];
      if (child.data->is_macro)
        runtime.SetMacroOutcome(child.slot_in_parent, child.runtime->outcome());
    }
    // (2) fire to quiescence.
    const TickResult result = runtime.Fire(tick, now_);
    if (result.livelocked) {
      StopBelow(index);
      return;
    }
    // (3) the level below.
    const internal::CompiledNet& net = *n.data->net;
    for (const ChildChange& change : *result.changes) {
      const int slot = net.child_of_place[static_cast<std::size_t>(change.place.value())];
      const ChildBinding& b = n.data->children[static_cast<std::size_t>(slot)];
      const bool stop = change.kind != ChildChange::Kind::kStart;
      const bool start = change.kind != ChildChange::Kind::kStop;
      if (b.kind == ChildBinding::Kind::kNet) {
        if (stop) Deactivate(b.node);
        if (start) Activate(b.node);
      } else {
        if (stop) StopAction(index, slot);
        if (start) StartAction(index, slot);
      }
    }
    for (int slot : n.running_actions) {
      const std::size_t s = static_cast<std::size_t>(slot);
      n.actions[s]->Step(*n.contexts[s]);
    }
    for (std::size_t k = 0; k < n.running_children.size(); ++k) Process(n.running_children[k]);
  }

  HierarchyExecutor* owner_;
  Duration now_{0};
  std::vector<PredicateFn> predicate_fns_;
  std::vector<std::uint64_t> predicate_tick_;
  std::vector<std::uint8_t> predicate_value_;
  std::vector<EventTargets> events_;

  friend class HierarchyExecutor;
};

HierarchyExecutor::HierarchyExecutor(const Hierarchy& hierarchy,
                                     const PredicateRegistry& predicates,
                                     const ActionRegistry& actions, ExecutorOptions options)
    : hierarchy_(hierarchy),
      impl_(std::make_unique<Impl>(this, *hierarchy.data_, predicates, actions, options)) {}

HierarchyExecutor::~HierarchyExecutor() = default;

void HierarchyExecutor::Tick(Duration now) {
  ++tick_;
  impl_->Tick(now);
}

void HierarchyExecutor::Stop() {
  impl_->Stop();
}

int HierarchyExecutor::RaiseEvent(std::string_view name) {
  return impl_->RaiseEvent(name);
}

bool HierarchyExecutor::IsRunning(int node) const {
  return impl_->nodes_.at(static_cast<std::size_t>(node)).active;
}

int HierarchyExecutor::FindNode(std::string_view path) const {
  for (int i = 0; i < hierarchy_.num_nodes(); ++i) {
    if (hierarchy_.node(i).path == path) return i;
  }
  return -1;
}

std::vector<int> HierarchyExecutor::RunningNodes() const {
  std::vector<int> out;
  std::vector<int> pending{0};
  if (!impl_->nodes_[0].active) return out;
  while (!pending.empty()) {
    const int i = pending.back();
    pending.pop_back();
    out.push_back(i);
    const auto& children = impl_->nodes_[static_cast<std::size_t>(i)].running_children;
    pending.insert(pending.end(), children.rbegin(), children.rend());
  }
  return out;
}

const Marking& HierarchyExecutor::marking(int node) const {
  return impl_->nodes_.at(static_cast<std::size_t>(node)).runtime->marking();
}

NetStatus HierarchyExecutor::status(int node) const {
  return impl_->nodes_.at(static_cast<std::size_t>(node)).runtime->status();
}

std::vector<std::string> HierarchyExecutor::RunningActions() const {
  std::vector<std::string> out;
  for (int i : RunningNodes()) {
    const Impl::Node& n = impl_->nodes_[static_cast<std::size_t>(i)];
    for (int slot : n.running_actions) {
      out.push_back(n.data->info.path + ":" +
                    std::string(n.contexts[static_cast<std::size_t>(slot)]->action_name()));
    }
  }
  return out;
}

void HierarchyExecutor::CollectRunningActions(std::vector<ActionRef>* out) const {
  out->clear();
  if (!impl_->nodes_[0].active) return;
  // Depth first in place order, as RunningNodes(), without its vector.
  struct Walker {
    const Impl& impl;
    std::vector<ActionRef>* out;
    void Visit(int i) const {
      const Impl::Node& n = impl.nodes_[static_cast<std::size_t>(i)];
      for (int slot : n.running_actions) {
        out->push_back(ActionRef{i, n.data->info.path,
                                 n.contexts[static_cast<std::size_t>(slot)]->action_name()});
      }
      for (int c : n.running_children) Visit(c);
    }
  };
  Walker{*impl_, out}.Visit(0);
}

Subscription HierarchyExecutor::Subscribe(NetObserver& observer) {
  return impl_->observers_.Subscribe(observer);
}

}  // namespace petrel::cortex
