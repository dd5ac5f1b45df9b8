#include "petrel/cortex/analysis/ctmc.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "ctmc_kernels.h"
#include "ctmc_solvers.h"

namespace petrel::cortex {

double RateMatrix::coeff(int i, int j) const {
  const auto first = row_index.begin() + col_starts[static_cast<std::size_t>(j)];
  const auto last = row_index.begin() + col_starts[static_cast<std::size_t>(j) + 1];
  const auto it = std::lower_bound(first, last, i);
  if (it == last || *it != i) return 0.0;
  return rate(it - row_index.begin());
}

Ctmc MakeCtmc(int num_states, const std::vector<CtmcEdge>& edges, std::vector<double> initial) {
  if (num_states < 0) throw std::invalid_argument("a chain cannot have a negative state count");
  const auto n = static_cast<std::size_t>(num_states);
  if (initial.size() != n) {
    throw std::invalid_argument("the initial distribution has " + std::to_string(initial.size()) +
                                " entries for " + std::to_string(num_states) + " states");
  }
  for (const CtmcEdge& e : edges) {
    if (e.from < 0 || e.from >= num_states || e.to < 0 || e.to >= num_states) {
      throw std::invalid_argument("edge " + std::to_string(e.from) + " -> " + std::to_string(e.to) +
                                  " leaves the " + std::to_string(num_states) + " states");
    }
    if (e.from == e.to) {
      throw std::invalid_argument("edge " + std::to_string(e.from) + " -> " + std::to_string(e.to) +
                                  " is a self-loop");
    }
    if (!(e.rate > 0.0) || !std::isfinite(e.rate)) {
      throw std::invalid_argument("edge " + std::to_string(e.from) + " -> " + std::to_string(e.to) +
                                  " has rate " + std::to_string(e.rate));
    }
  }
  // Bucket the edges by column, sort each column by row, merge repeated pairs.
  std::vector<int> start(n + 1, 0);
  for (const CtmcEdge& e : edges) ++start[static_cast<std::size_t>(e.to) + 1];
  for (std::size_t j = 0; j < n; ++j) start[j + 1] += start[j];
  std::vector<std::pair<int, double>> entries(edges.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const CtmcEdge& e : edges) {
    entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(e.to)]++)] = {e.from, e.rate};
  }
  Ctmc c;
  c.exit_rates.assign(n, 0.0);
  c.initial = std::move(initial);
  c.rates.col_starts.assign(n + 1, 0);
  for (std::size_t j = 0; j < n; ++j) {
    const auto first = entries.begin() + start[j];
    const auto last = entries.begin() + start[j + 1];
    std::sort(first, last);
    for (auto it = first; it != last; ++it) {
      if (it != first && std::prev(it)->first == it->first) {
        c.rates.value.back() += it->second;
      } else {
        c.rates.row_index.push_back(it->first);
        c.rates.value.push_back(it->second);
      }
      c.exit_rates[static_cast<std::size_t>(it->first)] += it->second;
    }
    c.rates.col_starts[j + 1] = static_cast<int>(c.rates.value.size());
  }
  return c;
}

double GeneratorResidual(const Ctmc& ctmc, const std::vector<double>& x) {
  if (x.size() != static_cast<std::size_t>(ctmc.num_states())) {
    throw std::invalid_argument("a distribution of " + std::to_string(x.size()) +
                                " entries for a chain of " + std::to_string(ctmc.num_states()) +
                                " states");
  }
  gspn_internal::CheckShape(ctmc);
  return gspn_internal::GeneratorResidual(ctmc, x.data());
}

namespace gspn_internal {

void CheckShape(const Ctmc& ctmc) {
  const RateMatrix& q = ctmc.rates;
  const std::size_t n = ctmc.exit_rates.size();
  const std::size_t rates = !q.code8.empty()    ? q.code8.size()
                            : !q.code16.empty() ? q.code16.size()
                                                : q.value.size();
  // At most one of the three holds the rates.
  const int stores = int{!q.value.empty()} + int{!q.code8.empty()} + int{!q.code16.empty()};
  bool codes_fit = stores <= 1;
  if (!q.code8.empty()) {
    codes_fit = codes_fit && *std::max_element(q.code8.begin(), q.code8.end()) < q.table.size();
  } else if (!q.code16.empty()) {
    codes_fit = codes_fit && *std::max_element(q.code16.begin(), q.code16.end()) < q.table.size();
  }
  const bool fits = !q.col_starts.empty() && q.col_starts.size() == n + 1 &&
                    ctmc.initial.size() == n && q.col_starts.front() == 0 &&
                    q.row_index.size() == rates && codes_fit &&
                    static_cast<std::size_t>(q.col_starts.back()) == rates;
  if (!fits) {
    throw std::invalid_argument(
        "inconsistent Ctmc: " + std::to_string(n) + " exit rates, " +
        std::to_string(ctmc.initial.size()) + " initial probabilities, " +
        std::to_string(q.col_starts.size()) + " column starts, " +
        std::to_string(q.row_index.size()) + " row indices, " + std::to_string(q.value.size()) +
        " rates, " + std::to_string(q.code8.size() + q.code16.size()) +
        " rate codes into a table of " + std::to_string(q.table.size()) +
        (codes_fit ? "" : " (a code beyond the table, or rates kept twice)"));
  }
}

double GeneratorResidual(const Ctmc& ctmc, const double* x) {
  return RateCodes(ctmc, false).Residual(ctmc, x);
}

}  // namespace gspn_internal
}  // namespace petrel::cortex
