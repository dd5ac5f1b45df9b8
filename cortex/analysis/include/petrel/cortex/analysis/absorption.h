#pragma once
/// @file
/// Mean time to absorption of a Ctmc: the expected time until a state without
/// exits is reached from the initial distribution.

#include <limits>

#include "petrel/cortex/analysis/ctmc.h"
#include "petrel/cortex/analysis/steady_state.h"

namespace petrel::cortex {

struct AbsorptionResult {
  bool has_absorbing_states = false;  ///< some state has no exits
  /// Probability of ever reaching an absorbing state.
  double probability = 0.0;
  /// E[time to absorption]; infinite when absorption is not certain (or there
  /// is no absorbing state).
  double mean_time = std::numeric_limits<double>::infinity();
  /// The distribution the chain ends in (the long-run distribution).
  SteadyStateResult long_run;
};

/// Solves sum_j z_j = E[T] where z (-Q_TT) = pi0_T over the transient states T
/// (Gauss-Seidel, or sparse LU for small chains), as part of SolveSteadyState().
AbsorptionResult AnalyzeAbsorption(const Ctmc& ctmc, const SteadyStateOptions& options = {});

}  // namespace petrel::cortex
