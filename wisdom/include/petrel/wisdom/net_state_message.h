#pragma once
/// @file
/// NetStateMessage: what a robot's running Petri nets are doing (the marked
/// places of each running net, the transitions fired since the previous
/// message), for recordings and the live view. Plain data; the bounds are the
/// wire's (idl/NetState.idl): whatever does not fit is counted, not lost unseen;
/// a name or path longer than its bound keeps its end, after "...".

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "petrel/wisdom/clock.h"

namespace petrel::wisdom {

inline constexpr std::size_t kMaxNetStateNets = 16;
inline constexpr std::size_t kMaxMarkedPlaces = 64;
inline constexpr std::size_t kMaxFiredTransitions = 32;
inline constexpr std::size_t kMaxNetStateName = 95;  ///< a place's or transition's name
inline constexpr std::size_t kMaxNetStatePath = 255;
inline constexpr std::size_t kMaxNetStateNetName = 63;

struct MarkedPlace {
  std::string place;
  std::uint32_t tokens = 0;
  friend bool operator==(const MarkedPlace& a, const MarkedPlace& b) {
    return a.place == b.place && a.tokens == b.tokens;
  }
};

/// One running net.
struct RunningNetState {
  std::string path;  ///< in the hierarchy, e.g. "TacticBase/RoleAttacker/BehaviorBaseAttack"
  std::string net;   ///< the net's name (its file `<net>.pnml`)
  std::vector<MarkedPlace> marked;   ///< in place order, at most kMaxMarkedPlaces
  std::uint32_t marked_dropped = 0;  ///< marked places beyond the bound
  std::vector<std::string> fired;    ///< since the previous message, in firing order
  std::uint32_t fired_dropped = 0;   ///< firings beyond kMaxFiredTransitions
  friend bool operator==(const RunningNetState& a, const RunningNetState& b) {
    return a.path == b.path && a.net == b.net && a.marked == b.marked &&
           a.marked_dropped == b.marked_dropped && a.fired == b.fired &&
           a.fired_dropped == b.fired_dropped;
  }
};

struct NetStateMessage {
  std::string team;
  int robot = 0;
  std::uint64_t sequence_number = 0;
  Time stamp{0};
  std::uint64_t tick = 0;             ///< the executor's tick it describes
  std::vector<RunningNetState> nets;  ///< outermost first, at most kMaxNetStateNets
  friend bool operator==(const NetStateMessage& a, const NetStateMessage& b) {
    return a.team == b.team && a.robot == b.robot && a.sequence_number == b.sequence_number &&
           a.stamp == b.stamp && a.tick == b.tick && a.nets == b.nets;
  }
};

}  // namespace petrel::wisdom
