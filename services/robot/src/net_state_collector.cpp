#include "petrel/robot/net_state_collector.h"

#include <algorithm>

namespace petrel::robot {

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
    n.path = path;
    if (r.net != nullptr) n.net = r.net->name();
    for (int p = 0; p < r.marking.num_places(); ++p) {
      const int tokens = r.marking[cortex::PlaceId(p)];
      if (tokens <= 0) continue;
      if (n.marked.size() == wisdom::kMaxMarkedPlaces) {
        ++n.marked_dropped;
        continue;
      }
      n.marked.push_back({r.net != nullptr ? r.net->place(cortex::PlaceId(p)).name : "",
                          static_cast<std::uint32_t>(tokens)});
    }
    for (cortex::TransitionId t : r.fired) {
      n.fired.push_back(r.net != nullptr ? r.net->transition(t).name : "");
    }
    n.fired_dropped = r.fired_dropped;
    r.fired.clear();
    r.fired_dropped = 0;
  }
  changed_ = false;
}

}  // namespace petrel::robot
