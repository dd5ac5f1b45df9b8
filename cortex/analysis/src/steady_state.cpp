#include "petrel/cortex/analysis/steady_state.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "ctmc_solvers.h"

namespace petrel::cortex {

SteadyStateResult SolveSteadyState(const Ctmc& ctmc, const SteadyStateOptions& options) {
  if (!(options.omega > 0.0 && options.omega < 2.0)) {
    throw std::invalid_argument("SOR omega must be in (0, 2)");
  }
  gspn_internal::CheckShape(ctmc);
  const int n = ctmc.num_states();
  if (n == 0) throw std::invalid_argument("a chain without states has no steady state");
  const bool iterative = options.method == SteadyStateMethod::kGaussSeidel ||
                         (options.method == SteadyStateMethod::kAuto && n > options.direct_limit);
  if (!options.order.empty()) {
    const std::vector<int>& order = options.order;
    std::vector<char> seen(static_cast<std::size_t>(n), 0);
    bool permutation = order.size() == static_cast<std::size_t>(n);
    for (std::size_t k = 0; permutation && k < order.size(); ++k) {
      permutation = order[k] >= 0 && order[k] < n && !seen[static_cast<std::size_t>(order[k])];
      if (permutation) seen[static_cast<std::size_t>(order[k])] = 1;
    }
    if (!permutation) {
      throw std::invalid_argument("the sweep order is not a permutation of the " +
                                  std::to_string(n) + " states");
    }
    // The direct solver does not sweep: no copy for it.
    if (iterative) {
      SteadyStateOptions unordered = options;
      unordered.order.clear();
      SteadyStateResult r = SolveSteadyState(gspn_internal::SubChain(ctmc, order), unordered);
      std::vector<double> probabilities(order.size());
      std::vector<double> sojourn(order.size());
      for (std::size_t k = 0; k < order.size(); ++k) {
        probabilities[static_cast<std::size_t>(order[k])] = r.probabilities[k];
        sojourn[static_cast<std::size_t>(order[k])] = r.sojourn[k];
      }
      r.probabilities = std::move(probabilities);
      r.sojourn = std::move(sojourn);
      return r;
    }
  }
  SteadyStateResult out;
  out.sojourn.assign(static_cast<std::size_t>(n), 0.0);
  // The usual case: one initial state, which every state reaches.
  const auto first = std::find(ctmc.initial.begin(), ctmc.initial.end(), 1.0);
  const int start = static_cast<int>(first - ctmc.initial.begin());
  if (first != ctmc.initial.end() && gspn_internal::AllReach(ctmc, start)) {
    gspn_internal::StationaryResult r = gspn_internal::SolveIrreducible(ctmc, options);
    out.probabilities.assign(r.pi.data(), r.pi.data() + r.pi.size());
    out.residual = r.residual;
    out.iterations = r.iterations;
    out.method = r.method;
    out.bottom_components = 1;
    out.irreducible = true;
    out.absorption_probability = n == 1 ? 1.0 : 0.0;
    return out;
  }

  const gspn_internal::Components c = gspn_internal::FindComponents(ctmc);
  std::vector<char> transient(static_cast<std::size_t>(n), 0);
  for (int s = 0; s < n; ++s) {
    transient[static_cast<std::size_t>(s)] =
        !c.bottom[static_cast<std::size_t>(c.component[static_cast<std::size_t>(s)])];
  }
  out.sojourn =
      gspn_internal::SolveSojourn(ctmc, transient, ctmc.initial, options, &out.iterations);

  // Mass entering each bottom component: initial mass plus the flow from the
  // transient states.
  std::vector<double> reach(static_cast<std::size_t>(c.count), 0.0);
  const int* outer = ctmc.rates.col_starts.data();
  const int* inner = ctmc.rates.row_index.data();
  for (int j = 0; j < n; ++j) {
    if (transient[static_cast<std::size_t>(j)]) continue;
    double mass = ctmc.initial[static_cast<std::size_t>(j)];
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const auto i = static_cast<std::size_t>(inner[k]);
      if (transient[i]) mass += out.sojourn[i] * ctmc.rates.rate(k);
    }
    reach[static_cast<std::size_t>(c.component[static_cast<std::size_t>(j)])] += mass;
  }
  std::vector<std::vector<int>> members(static_cast<std::size_t>(c.count));
  for (int s = 0; s < n; ++s) {
    if (!transient[static_cast<std::size_t>(s)]) {
      members[static_cast<std::size_t>(c.component[static_cast<std::size_t>(s)])].push_back(s);
    }
  }
  out.probabilities.assign(static_cast<std::size_t>(n), 0.0);
  out.method = "trivial";
  for (int k = 0; k < c.count; ++k) {
    if (!c.bottom[static_cast<std::size_t>(k)]) continue;
    ++out.bottom_components;
    const std::vector<int>& states = members[static_cast<std::size_t>(k)];
    const double mass = reach[static_cast<std::size_t>(k)];
    if (states.size() == 1) {
      out.probabilities[static_cast<std::size_t>(states[0])] += mass;
      out.absorption_probability += mass;
      continue;
    }
    if (mass <= 0.0) continue;
    const Ctmc sub = gspn_internal::SubChain(ctmc, states);
    gspn_internal::StationaryResult r = gspn_internal::SolveIrreducible(sub, options);
    out.iterations = std::max(out.iterations, r.iterations);
    out.method = r.method;
    for (std::size_t i = 0; i < states.size(); ++i) {
      out.probabilities[static_cast<std::size_t>(states[i])] +=
          mass * r.pi[static_cast<Eigen::Index>(i)];
    }
  }
  Eigen::Map<Eigen::VectorXd> probabilities(out.probabilities.data(), n);
  const double total = probabilities.sum();
  if (total > 0.0) probabilities /= total;
  out.residual = gspn_internal::GeneratorResidual(ctmc, out.probabilities.data());
  out.irreducible = c.count == 1;
  return out;
}

}  // namespace petrel::cortex
