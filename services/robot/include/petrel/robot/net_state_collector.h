#pragma once
/// @file
/// NetStateCollector: what a robot's running nets are doing, gathered from
/// the executor's events (cortex::NetObserver) into the NetStateMessage the
/// robot publishes for recordings and the live view: the marking of every
/// running net and the transitions fired since the previous message.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "petrel/cortex/net_observer.h"
#include "petrel/wisdom/net_state_message.h"

namespace petrel::robot {

class NetStateCollector final : public cortex::NetObserver {
 public:
  void OnTransitionFired(const cortex::FiringEvent& event) override;
  void OnMarkingChanged(const cortex::MarkingEvent& event) override;
  void OnNetStarted(const cortex::NetLifecycleEvent& event) override;
  void OnNetStopped(const cortex::NetLifecycleEvent& event) override;

  /// Something changed since the last Fill() (a net started or stopped, a
  /// marking changed, a transition fired).
  bool changed() const { return changed_; }
  /// Writes the running nets (outermost first), their markings within the
  /// wire's bounds (what does not fit is counted in marked_dropped and
  /// fired_dropped) and the firings since the last call into @p out's
  /// `nets`, and clears the firings and changed(). Identity, stamp and tick
  /// are the caller's.
  void Fill(wisdom::NetStateMessage* out);

 private:
  struct Running {
    const cortex::PetriNet* net = nullptr;
    cortex::Marking marking;
    std::vector<cortex::TransitionId> fired;
    std::uint32_t fired_dropped = 0;
  };
  Running& At(const cortex::NetEventContext& where);

  // By path: a parent's path is a prefix of its children's, so the map's
  // order puts the outermost net first.
  std::map<std::string, Running, std::less<>> running_;
  bool changed_ = false;
};

}  // namespace petrel::robot
