#pragma once
/// @file
/// EventRelay: the events the team's actions raised during a tick, to be
/// raised again in every running net of the robot's hierarchy after it.
///
/// A Send action raises its event in the behaviour net that runs it (thesis
/// 3.1.2: the action loses its token once the message is out). The
/// BehaviorCoordinator net that selected a single-action behaviour such as
/// BehaviorSendStaticPassRequest waits for the same event one level up; the
/// robot core hands every relayed name to HierarchyExecutor::RaiseEvent()
/// between ticks, which raises it in every running net waiting for it.

#include <string>
#include <vector>

namespace petrel::robot {

class EventRelay {
 public:
  EventRelay() = default;
  EventRelay(const EventRelay&) = delete;
  EventRelay& operator=(const EventRelay&) = delete;

  /// Queues @p event (once: raising an event twice before a tick is raising it once).
  void Raise(const std::string& event);
  /// The queued events, oldest first; the queue is then empty.
  std::vector<std::string> Take();
  bool empty() const { return events_.empty(); }

 private:
  std::vector<std::string> events_;
};

}  // namespace petrel::robot
