#pragma once
// Private to the GSPN analysis: the building blocks of the steady-state and
// absorption solvers (components, Gauss-Seidel sweeps, sparse LU solves).

#include <vector>

#include <Eigen/Core>

#include "petrel/cortex/analysis/ctmc.h"
#include "petrel/cortex/analysis/steady_state.h"

namespace petrel::cortex::gspn_internal {

/// ||x Q||_inf for @p x of ctmc.num_states() entries (GeneratorResidual()).
double GeneratorResidual(const Ctmc& ctmc, const double* x);

/// Throws std::invalid_argument unless the sizes of @p ctmc's vectors agree
/// (n states, n + 1 column starts from 0 to one row index and value per edge).
void CheckShape(const Ctmc& ctmc);

/// Strongly connected components of the chain's graph: component[s] for each
/// state, numbered 0..count-1; bottom[c] tells whether c has no exit.
struct Components {
  std::vector<int> component;
  std::vector<char> bottom;
  int count = 0;
};
Components FindComponents(const Ctmc& ctmc);

/// Whether every state can reach @p target (with target the only initial
/// state, that means the chain is irreducible).
bool AllReach(const Ctmc& ctmc, int target);

/// The stationary distribution of an irreducible @p ctmc.
struct StationaryResult {
  Eigen::VectorXd pi;
  double residual = 0.0;
  long long iterations = 0;
  std::string method;
};
StationaryResult SolveIrreducible(const Ctmc& ctmc, const SteadyStateOptions& options);

/// Expected time z_j spent in each state j with in_set[j] before leaving the
/// set, from the initial mass @p start: z (-Q_SS) = start_S. @pre every state
/// of the set can leave it.
std::vector<double> SolveSojourn(const Ctmc& ctmc, const std::vector<char>& in_set,
                                 const std::vector<double>& start,
                                 const SteadyStateOptions& options, long long* iterations);

/// The sub-chain on @p states (which must be closed), renumbered in that
/// order: states[k] becomes state k, with its initial probability (the
/// sub-chain's initial vector is not renormalized). Coded rates stay coded.
Ctmc SubChain(const Ctmc& ctmc, const std::vector<int>& states);

}  // namespace petrel::cortex::gspn_internal
