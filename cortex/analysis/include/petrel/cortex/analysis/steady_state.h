#pragma once
/// @file
/// The long-run (steady-state) distribution of a Ctmc from its initial
/// distribution: a direct sparse LU solve for small chains, Gauss-Seidel or
/// SOR with a residual check for large ones; reducible chains are split into
/// their bottom strongly connected components.

#include <functional>
#include <string>
#include <vector>

#include "petrel/cortex/analysis/ctmc.h"

namespace petrel::cortex {

enum class SteadyStateMethod {
  kAuto,         ///< direct up to `direct_limit` states, else SOR(1.2), else Gauss-Seidel
  kDirect,       ///< sparse LU (COLAMD ordering)
  kGaussSeidel,  ///< forward Gauss-Seidel; SOR when omega != 1
};

/// Reported by the iterative solvers, from the solving thread.
struct SolverProgress {
  const char* phase = "";  ///< "steady", "sojourn" or "transient"
  long long iteration = 0;
  long long iterations = 0;  ///< planned total (transient), else 0
  double change = 0.0;       ///< the last sweep's largest relative change (steady, sojourn)
  double seconds = 0.0;
};

struct SteadyStateOptions {
  SteadyStateMethod method = SteadyStateMethod::kAuto;
  /// Iterate until the largest relative change of a sweep is at most this
  /// (PRISM's criterion), then until the residual ||pi Q||_inf divided by the
  /// largest exit rate is at most `tolerance` as well.
  double tolerance = 1e-10;
  /// SOR relaxation factor in (0, 2) for kGaussSeidel; 1 is Gauss-Seidel.
  /// kAuto tries 1.2 and falls back to 1 if a sweep grows the change tenfold.
  double omega = 1.0;
  long long max_iterations = 100000;
  int direct_limit = 2000;  ///< kAuto solves chains up to this many states directly
  /// Called about every `progress_period_ms` while iterating. Nullable.
  std::function<void(const SolverProgress&)> progress;
  int progress_period_ms = 1000;
};

struct SteadyStateResult {
  std::vector<double> probabilities;  ///< the long-run distribution (n, sums to 1)
  double residual = 0.0;              ///< ||pi Q||_inf of `probabilities`
  long long iterations = 0;           ///< sweeps of the iterative method (0 for direct)
  std::string method;                 ///< "direct", "gauss-seidel", "sor(omega)" or "trivial"
  int bottom_components = 0;          ///< closed classes of the chain
  bool irreducible = false;
  std::vector<double> sojourn;  ///< expected time spent in each transient state (n; 0 elsewhere)
  /// Probability of ending in an absorbing state (a state without exits).
  double absorption_probability = 0.0;
};

/// The long-run distribution lim_{t->inf} pi(t) of @p ctmc from its initial
/// distribution. For an irreducible chain that is its stationary
/// distribution; otherwise the mixture of the bottom components' stationary
/// distributions, weighted by the probability of reaching each.
/// @throws std::runtime_error if the iterative method does not converge in
/// `max_iterations`; std::invalid_argument for an omega outside (0, 2), a
/// chain without states, or one whose vectors' sizes disagree.
SteadyStateResult SolveSteadyState(const Ctmc& ctmc, const SteadyStateOptions& options = {});

}  // namespace petrel::cortex
