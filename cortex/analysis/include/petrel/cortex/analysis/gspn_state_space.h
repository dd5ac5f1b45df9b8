#pragma once
/// @file
/// GspnStateSpace: the tangible reachability graph of a GSPN as a CTMC, with
/// every vanishing marking (one that enables an immediate transition)
/// eliminated on the fly. See docs/gspn.md for the semantics.

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "petrel/cortex/analysis/ctmc.h"
#include "petrel/cortex/ids.h"
#include "petrel/cortex/marking.h"
#include "petrel/cortex/net.h"

namespace petrel::cortex {

/// A net that has no well-defined GSPN meaning: an inescapable loop of
/// immediate transitions, a negative rate, immediates whose weights sum to 0,
/// too many states, ...; what() names the markings or transitions involved.
class GspnError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reported while exploring, from the exploring thread.
struct StateSpaceProgress {
  std::uint64_t tangible = 0;   ///< tangible markings found
  std::uint64_t expanded = 0;   ///< tangible markings whose successors are known
  std::uint64_t vanishing = 0;  ///< vanishing markings found
  std::uint64_t edges = 0;      ///< CTMC edges so far
  double seconds = 0.0;
};

struct StateSpaceOptions {
  /// Stop with GspnError once this many tangible markings are found (0: up to 2^32 - 2).
  std::uint64_t max_states = 0;
  /// Called about every `progress_period_ms` while exploring. Nullable.
  std::function<void(const StateSpaceProgress&)> progress;
  int progress_period_ms = 1000;
};

/// The CTMC of a GSPN and the markings behind its states.
///
/// Semantics (docs/gspn.md): a marking that enables an immediate transition
/// is vanishing; there, only the enabled immediates of the highest priority
/// may fire, each with probability weight / (sum of their weights). In a
/// tangible marking every enabled timed transition races with rate
/// rate(m) * (enabling degree if infinite_server). Arcs: inputs need `weight`
/// tokens, inhibitors disable at `weight` tokens or more, and a place with a
/// PIPE2 capacity > 0 may not exceed it. Vanishing markings (also in loops)
/// are replaced by the distribution over the tangible markings they lead to.
class GspnStateSpace {
 public:
  GspnStateSpace(GspnStateSpace&&) noexcept;
  GspnStateSpace& operator=(GspnStateSpace&&) noexcept;
  GspnStateSpace(const GspnStateSpace&) = delete;
  GspnStateSpace& operator=(const GspnStateSpace&) = delete;
  ~GspnStateSpace();

  /// Explores @p net from its initial marking.
  /// @throws GspnError when the net has no GSPN meaning (see the class comment).
  /// @throws std::domain_error if a rate expression divides by zero.
  static GspnStateSpace Build(const PetriNet& net, const StateSpaceOptions& options = {});

  const Ctmc& ctmc() const;
  int num_tangible() const;
  std::uint64_t num_vanishing() const;
  int num_places() const;

  /// The marking of tangible state @p s. @pre 0 <= s < num_tangible().
  Marking marking(int s) const;
  /// Writes the marking of state @p s to @p tokens (num_places() entries).
  void Tokens(int s, int* tokens) const;
  /// The firing rate of timed transition @p t in every tangible state (0 where
  /// it is disabled). @throws std::invalid_argument if @p t is immediate.
  std::vector<double> TransitionRates(TransitionId t) const;
  /// Bytes held by the chain and the stored markings.
  std::size_t memory_bytes() const;

  /// An order in which to sweep the states (SteadyStateOptions::order): the
  /// states sorted by marking, the net's first place most significant and
  /// larger counts first (PRISM's variable order for nets whose places follow
  /// its variables), when the chain's jumps lead against that order with less
  /// than half the probability they lead against the explored (breadth-first)
  /// one, or with @p always; else empty, the explored order. The comparison
  /// reads at most about 65 536 states' columns; the sort is made only when
  /// the marking order is taken.
  std::vector<int> SweepOrder(bool always = false) const;

 private:
  struct Impl;
  explicit GspnStateSpace(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace petrel::cortex
