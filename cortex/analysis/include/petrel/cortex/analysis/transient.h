#pragma once
/// @file
/// Transient distributions pi(t) of a Ctmc by uniformization, with the
/// Poisson series truncated on both sides (Fox and Glynn's approach) so that
/// the 1-norm error of each pi(t) is at most the stated bound.

#include <functional>
#include <vector>

#include "petrel/cortex/analysis/ctmc.h"
#include "petrel/cortex/analysis/steady_state.h"

namespace petrel::cortex {

/// Truncated, normalized Poisson(lambda) probabilities.
struct PoissonWeights {
  int left = 0;                 ///< first term kept
  int right = 0;                ///< last term kept
  std::vector<double> weights;  ///< right - left + 1 terms, summing to 1
  /// Upper bound on the Poisson mass outside [left, right].
  double tail_bound = 0.0;
};

/// The Poisson(@p lambda) weights needed for a 1-norm error of at most
/// @p epsilon (tail_bound <= epsilon / 2). @pre lambda >= 0, 0 < epsilon < 1.
PoissonWeights ComputePoissonWeights(double lambda, double epsilon);

struct TransientOptions {
  double epsilon = 1e-10;  ///< bound on the 1-norm error of each pi(t)
  bool keep_distributions = false;
  /// Called about every `progress_period_ms`. Nullable.
  std::function<void(const SolverProgress&)> progress;
  int progress_period_ms = 1000;
};

struct TransientPoint {
  double time = 0.0;
  std::vector<double> values;        ///< one per reward vector: pi(t) . reward
  std::vector<double> distribution;  ///< pi(t) (n), when keep_distributions
  double error_bound = 0.0;          ///< ||pi(t) - computed||_1 <= error_bound
  int left = 0, right = 0;           ///< Poisson terms used
};

struct TransientResult {
  std::vector<TransientPoint> points;  ///< in the order of the times given
  double uniformization_rate = 0.0;    ///< the largest exit rate
  long long iterations = 0;            ///< vector-matrix products
};

/// pi(t) = pi0 exp(Q t) for every t of @p times (each >= 0) and the values
/// pi(t) . r for every r of @p rewards (each of ctmc.num_states()).
/// A reward with |r| <= R has error at most R * error_bound.
/// @throws std::invalid_argument on a negative or non-finite time, a reward
/// vector whose size is not ctmc.num_states(), or a chain whose vectors'
/// sizes disagree.
TransientResult SolveTransient(const Ctmc& ctmc, const std::vector<double>& times,
                               const std::vector<std::vector<double>>& rewards,
                               const TransientOptions& options = {});

}  // namespace petrel::cortex
