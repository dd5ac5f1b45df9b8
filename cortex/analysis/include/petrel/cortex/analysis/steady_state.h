#pragma once
/// @file
/// The long-run (steady-state) distribution of a Ctmc from its initial
/// distribution: a direct sparse LU solve for small chains; for large ones
/// SOR, Gauss-Seidel and BiCGSTAB, each abandoned for the next as soon as it
/// stops contracting, stopping on the sweep's change and the residual;
/// reducible chains are split into their bottom strongly connected components.

#include <functional>
#include <string>
#include <vector>

#include "petrel/cortex/analysis/ctmc.h"

namespace petrel::cortex {

enum class SteadyStateMethod {
  /// Direct up to `direct_limit` states; above, SOR(1.2), then Gauss-Seidel,
  /// then BiCGSTAB with a diagonal preconditioner, then Gauss-Seidel again
  /// from the best vector so far: each method gives way when it diverges or
  /// stalls (see SteadyStateOptions::stall_window).
  kAuto,
  kDirect,       ///< sparse LU (COLAMD ordering)
  kGaussSeidel,  ///< forward Gauss-Seidel; SOR when omega != 1
};

/// Reported by the iterative solvers, from the solving thread.
struct SolverProgress {
  const char* phase = "";   ///< "steady", "sojourn" or "transient"
  const char* method = "";  ///< the method iterating: "sor(1.2)", "gauss-seidel", "bicgstab"
  long long iteration = 0;
  long long iterations = 0;  ///< planned total (transient), else 0
  double change = 0.0;       ///< the last sweep's largest relative change (steady, sojourn)
  /// The last residual ||x Q||_inf / max exit rate computed (steady), else -1:
  /// the solver stops when it is at most `target`.
  double residual = -1.0;
  double target = 0.0;
  double seconds = 0.0;
};

struct SteadyStateOptions {
  SteadyStateMethod method = SteadyStateMethod::kAuto;
  /// The steady state is reached when a sweep's largest relative change is at
  /// most this (PRISM's criterion) and the residual ||pi Q||_inf divided by
  /// the largest exit rate is too; the sojourn times when the change is.
  double tolerance = 1e-10;
  /// SOR relaxation factor in (0, 2) for kGaussSeidel; 1 is Gauss-Seidel.
  double omega = 1.0;
  long long max_iterations = 100000;  ///< sweeps (or Krylov steps) in all
  int direct_limit = 2000;            ///< kAuto solves chains up to this many states directly
  /// A method stalls when its best residual has not halved over this many
  /// sweeps: kAuto moves to the next method, an explicit method goes on and
  /// says so (`notice`). Contracting slower than that would take more than
  /// 1 600 sweeps for ten decades.
  int stall_window = 50;
  /// Threads for the Gauss-Seidel and SOR sweeps of chains of at least
  /// `parallel_states` states (0: two, or one on a single core). With k > 1
  /// the states are cut into k blocks of about as many edges each, swept at
  /// once: Gauss-Seidel within a block, which reads the other blocks' values
  /// of the previous sweep (Jacobi between blocks). A sweep then takes about
  /// 1/k of the time on k free cores, and more sweeps are needed (Kanban
  /// N = 5: 108 instead of 90); on a machine whose cores are busy it is
  /// slower, hence one by default (docs/measurements-gspn.md).
  int threads = 1;
  int parallel_states = 100000;
  /// Called about every `progress_period_ms` while iterating. Nullable.
  std::function<void(const SolverProgress&)> progress;
  int progress_period_ms = 1000;
  /// Called with one sentence when a method stalls, diverges or is abandoned
  /// (whether or not progress is reported). Nullable.
  std::function<void(const std::string&)> notice;
  /// Empty, or a permutation of the states: the order in which the iterative
  /// methods sweep them (Gauss-Seidel's speed depends on it: the fewer rates
  /// lead against the order, the fewer sweeps). The chain is then solved as a
  /// renumbered copy, order[k] becoming state k; the result is in the chain's
  /// own numbering. GspnStateSpace::SweepOrder() proposes one.
  std::vector<int> order;
};

struct SteadyStateResult {
  std::vector<double> probabilities;  ///< the long-run distribution (n, sums to 1)
  double residual = 0.0;              ///< ||pi Q||_inf of `probabilities`
  long long iterations = 0;           ///< sweeps and Krylov steps of every method tried (0: direct)
  /// The method that reached the answer: "direct", "gauss-seidel", "sor(omega)",
  /// "bicgstab" or "trivial"; with kAuto, the ones abandoned before it come
  /// first, e.g. "sor(1.2) > gauss-seidel".
  std::string method;
  int bottom_components = 0;  ///< closed classes of the chain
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
/// chain without states, one whose vectors' sizes disagree, or an `order`
/// that is not a permutation of its states.
SteadyStateResult SolveSteadyState(const Ctmc& ctmc, const SteadyStateOptions& options = {});

}  // namespace petrel::cortex
