#pragma once
// pnet's progress lines: the analysis library's progress callbacks turned into
// the one progress line of the executables (services::Progress: info on
// stderr, after 5 s, every 5 s or tenth; percent and time left where the total
// is known). The library only reports; pnet logs.

#include <functional>

#include "petrel/cortex/analysis/gspn_state_space.h"
#include "petrel/cortex/analysis/steady_state.h"
#include "petrel/cortex/reachability.h"

namespace petrel::pnet {

/// Tangible markings expanded, found and still to expand (no total exists).
std::function<void(const cortex::StateSpaceProgress&)> StateSpaceReporter();

/// Transient: products done of those planned, with the time left. Steady
/// sweeps: the method, its residual against the target (and the sweep's
/// change); sojourn sweeps: the change against @p tolerance. Once the deciding
/// quantity has fallen over a few sweeps, the time left at that rate of
/// convergence (geometric: its log falls linearly with the sweeps).
std::function<void(const cortex::SolverProgress&)> SolverReporter(double tolerance);

/// Reachability: states expanded and found; the liveness pass visits a known
/// number of states, so it has percent and time left.
std::function<void(const cortex::ReachabilityProgress&)> ReachabilityReporter();

}  // namespace petrel::pnet
