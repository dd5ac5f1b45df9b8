#include "petrel/robot/event_relay.h"

#include <algorithm>

namespace petrel::robot {

void EventRelay::Raise(const std::string& event) {
  if (std::find(events_.begin(), events_.end(), event) == events_.end()) events_.push_back(event);
}

std::vector<std::string> EventRelay::Take() {
  std::vector<std::string> out;
  out.swap(events_);
  return out;
}

}  // namespace petrel::robot
