#pragma once
/// @file
/// Ctmc: the continuous-time Markov chain of a GSPN's tangible markings, as a
/// sparse rate matrix stored by column (the rates into each state), which is
/// the layout Gauss-Seidel and the vector-matrix products of uniformization
/// read.

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace petrel::cortex {

/// A finite CTMC with an initial distribution.
///
/// `rates` holds the off-diagonal generator entries: rates.coeff(i, j) is the
/// rate from state i to state j (i != j; no diagonal entries are stored). It
/// is column-major, so column j lists the states that lead into j. The
/// generator is Q = rates - diag(exit_rates).
struct Ctmc {
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> rates;  ///< (n x n), no diagonal
  Eigen::VectorXd exit_rates;                               ///< row sums of rates (n)
  Eigen::VectorXd initial;  ///< initial distribution over the states (n), sums to 1

  int num_states() const { return static_cast<int>(exit_rates.size()); }
  /// Off-diagonal non-zeros (edges of the chain).
  long long num_edges() const { return rates.nonZeros(); }
};

/// The residual ||x Q||_inf of a distribution @p x (x is used as given).
double GeneratorResidual(const Ctmc& ctmc, const Eigen::VectorXd& x);

}  // namespace petrel::cortex
