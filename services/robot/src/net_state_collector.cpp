#include "petrel/robot/net_state_collector.h"

#include <algorithm>

namespace petrel::robot {
namespace {

// @p name within @p bound characters: its end (the innermost net of a path,
// a name's distinguishing tail) after "...".
std::string Fit(const std::string& name, std::size_t bound) {
  if (name.size() <= bound) return name;
  return "..." + name.substr(name.size() - (bound - 3));
}

}  // namespace

NetStateCollector::Running& NetStateCollector::At(const cortex::NetEventContext& where) {
  auto it = running_.find(where.net_path);
  if (it == running_.end()) it = running_.emplace(std::string(where.net_path), Running{}).first;
  if (where.net != nullptr) it->second.net = where.net;
  changed_ = true;
  return it->second;
}

void NetStateCollector::OnTransitionFired(const cortex::FiringEvent& event) {
  Running& r = At(event.where);
  r.marking = event.marking;
  if (r.fired.size() < wisdom::kMaxFiredTransitions) {
    r.fired.push_back(event.transition);
  } else {
    ++r.fired_dropped;
  }
}

void NetStateCollector::OnMarkingChanged(const cortex::MarkingEvent& event) {
  At(event.where).marking = event.marking;
}

void NetStateCollector::OnNetStarted(const cortex::NetLifecycleEvent& event) {
  At(event.where);
}

void NetStateCollector::OnNetStopped(const cortex::NetLifecycleEvent& event) {
  const auto it = running_.find(event.where.net_path);
  if (it != running_.end()) running_.erase(it);
  changed_ = true;
}

void NetStateCollector::Fill(wisdom::NetStateMessage* out) {
  out->nets.clear();
  for (auto& [path, r] : running_) {
    if (out->nets.size() == wisdom::kMaxNetStateNets) break;  // deeper than any team's hierarchy
    wisdom::RunningNetState& n = out->nets.emplace_back();
    n.path = Fit(path, wisdom::kMaxNetStatePath);
    if (r.net != nullptr) n.net = Fit(r.net->name(), wisdom::kMaxNetStateNetName);
    for (int p = 0; p < r.marking.num_places(); ++p) {
      const int tokens = r.marking[cortex::PlaceId(p)];
      if (tokens <= 0) continue;
      if (n.marked.size() == wisdom::kMaxMarkedPlaces) {
        ++n.marked_dropped;
        continue;
      }
      n.marked.push_back({r.net != nullptr
                              ? Fit(r.net->place(cortex::PlaceId(p)).name, wisdom::kMaxNetStateName)
                              : "",
                          static_cast<std::uint32_t>(tokens)});
    }
    for (cortex::TransitionId t : r.fired) {
      n.fired.push_back(r.net != nullptr ? Fit(r.net->transition(t).name, wisdom::kMaxNetStateName)
                                         : "");
    }
    n.fired_dropped = r.fired_dropped;
    r.fired.clear();
    r.fired_dropped = 0;
  }
  changed_ = false;
}

}  // namespace petrel::robot
