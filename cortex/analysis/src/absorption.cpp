#include "petrel/cortex/analysis/absorption.h"

#include <Eigen/Core>

namespace petrel::cortex {

AbsorptionResult AnalyzeAbsorption(const Ctmc& ctmc, const SteadyStateOptions& options) {
  AbsorptionResult out;
  for (int s = 0; s < ctmc.num_states(); ++s) {
    if (ctmc.exit_rates[static_cast<std::size_t>(s)] == 0.0) out.has_absorbing_states = true;
  }
  out.long_run = SolveSteadyState(ctmc, options);
  out.probability = out.long_run.absorption_probability;
  // Absorption is certain when (up to the solver's precision) all the mass ends
  // in absorbing states; the mean time is then the total expected sojourn.
  if (out.has_absorbing_states && out.probability >= 1.0 - 1e-9) {
    const std::vector<double>& z = out.long_run.sojourn;
    out.mean_time =
        Eigen::Map<const Eigen::VectorXd>(z.data(), static_cast<Eigen::Index>(z.size())).sum();
  }
  return out;
}

}  // namespace petrel::cortex
