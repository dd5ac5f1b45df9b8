#pragma once
/// @file
/// Ctmc: the continuous-time Markov chain of a GSPN's tangible markings, as a
/// sparse rate matrix stored by column (the rates into each state), which is
/// the layout Gauss-Seidel and the vector-matrix products of uniformization
/// read. Plain vectors only: the solvers' linear algebra stays inside the
/// library.

#include <cstdint>
#include <vector>

namespace petrel::cortex {

/// The off-diagonal rates of a Ctmc in compressed sparse column (CSC) form.
///
/// Column j lists the states that lead into state j: for every k in
/// [col_starts[j], col_starts[j + 1]) there is an edge from state
/// row_index[k] to state j at rate value[k]. `col_starts` has n + 1 entries
/// (col_starts[0] == 0, col_starts[n] == non_zeros()); `row_index` and
/// `value` have one entry per edge. The matrices this library builds have,
/// within each column, increasing rows, at most one entry per pair of
/// states, no diagonal entry and only positive rates. (The same arrays as a
/// compressed column-major Eigen::SparseMatrix<double, Eigen::ColMajor, int>
/// or a SuiteSparse CSC matrix.)
///
/// The rates are stored either as `value` (one double per edge) or, when the
/// chain has at most 65 536 distinct rates, coded: `value` is empty and the
/// rate of edge k is table[code8[k]] (at most 256 distinct rates) or
/// table[code16[k]]. A GSPN's state space is coded (5 or 6 bytes per edge
/// instead of 12: Kanban N = 6 has 111 M edges, 13 distinct rates); read a
/// rate with rate(k) to serve all three.
struct RateMatrix {
  std::vector<int> col_starts{0};     ///< n + 1 offsets into row_index (and value or code)
  std::vector<int> row_index;         ///< source state of each edge
  std::vector<double> value;          ///< rate of each edge; empty when coded
  std::vector<std::uint8_t> code8;    ///< when coded in a byte: index into table per edge
  std::vector<std::uint16_t> code16;  ///< when coded in two bytes: index into table per edge
  std::vector<double> table;          ///< when coded: the distinct rates

  /// n, the number of rows and of columns.
  int size() const { return static_cast<int>(col_starts.size()) - 1; }
  long long non_zeros() const { return static_cast<long long>(row_index.size()); }
  bool coded() const { return value.empty() && (!code8.empty() || !code16.empty()); }
  /// The rate of edge @p k. @pre 0 <= k < non_zeros().
  double rate(long long k) const {
    const auto i = static_cast<std::size_t>(k);
    if (!code8.empty()) return table[code8[i]];
    return code16.empty() ? value[i] : table[code16[i]];
  }
  /// The rate from state @p i to state @p j, 0 if there is no such edge
  /// (searches column j). @pre 0 <= i, j < size().
  double coeff(int i, int j) const;
};

/// A finite CTMC with an initial distribution.
///
/// `rates` holds the off-diagonal generator entries: rates.coeff(i, j) is the
/// rate from state i to state j (i != j; no diagonal entries are stored). It
/// is column-major, so column j lists the states that lead into j. The
/// generator is Q = rates - diag(exit_rates).
struct Ctmc {
  RateMatrix rates;                ///< (n x n), no diagonal
  std::vector<double> exit_rates;  ///< row sums of rates (n)
  std::vector<double> initial;     ///< initial distribution over the states (n), sums to 1

  int num_states() const { return static_cast<int>(exit_rates.size()); }
  /// Off-diagonal non-zeros (edges of the chain).
  long long num_edges() const { return rates.non_zeros(); }
};

/// One edge of a chain given to MakeCtmc().
struct CtmcEdge {
  int from = 0;
  int to = 0;
  double rate = 0.0;
};

/// The chain on states 0..@p num_states - 1 with @p edges (several edges of
/// one pair add up), exit rates their row sums, starting from @p initial
/// (num_states entries).
/// @throws std::invalid_argument on a state out of range, an edge from a
/// state to itself, a rate that is not positive and finite, or an initial
/// distribution of the wrong size.
Ctmc MakeCtmc(int num_states, const std::vector<CtmcEdge>& edges, std::vector<double> initial);

/// The residual ||x Q||_inf of a distribution @p x (x is used as given).
/// @throws std::invalid_argument unless x has ctmc.num_states() entries.
double GeneratorResidual(const Ctmc& ctmc, const std::vector<double>& x);

}  // namespace petrel::cortex
