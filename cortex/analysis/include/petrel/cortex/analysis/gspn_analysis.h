#pragma once
/// @file
/// One GSPN analysis from composed nets to numbers: parameter settings,
/// measures, the state space, and the steady-state, transient and absorption
/// solutions; what `pnet solve` and `pnet sensitivity` run.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "petrel/cortex/analysis/gspn_measure.h"
#include "petrel/cortex/analysis/gspn_state_space.h"
#include "petrel/cortex/analysis/net_composition.h"
#include "petrel/cortex/analysis/steady_state.h"
#include "petrel/cortex/analysis/transient.h"

namespace petrel::cortex {

/// The order of the steady-state sweeps (GspnStateSpace::SweepOrder()).
enum class SweepOrderChoice {
  kAuto,      ///< the marking order where the chain leads forward in it, else the explored one
  kExplored,  ///< breadth-first, as explored
  kMarking,   ///< by marking, the first place most significant
};

struct GspnAnalysisRequest {
  bool steady = false;
  std::vector<double> times;  ///< transient analysis at these times (none: skipped)
  bool absorption = false;
  std::vector<std::string> measures;  ///< `NAME=EXPR` (see ParseMeasure())
  StateSpaceOptions space;
  /// Without an `order` of its own, the steady state is swept in the order
  /// `sweep_order` picks when the chain is solved iteratively.
  SteadyStateOptions steady_options;
  SweepOrderChoice sweep_order = SweepOrderChoice::kAuto;
  TransientOptions transient_options;
};

struct GspnTransientRow {
  double time = 0.0;
  std::vector<double> values;  ///< one per measure
  double error_bound = 0.0;    ///< on each probability (times the reward bound otherwise)
};

struct GspnAnalysisReport {
  std::uint64_t tangible_states = 0;
  std::uint64_t vanishing_states = 0;
  long long ctmc_edges = 0;
  std::vector<std::string> measure_names;

  bool has_steady = false;
  std::vector<double> steady;  ///< one per measure
  double residual = 0.0;       ///< ||pi Q||_inf of the long-run distribution
  double max_exit_rate = 0.0;  ///< the chain's largest exit rate (the residual's scale)
  long long steady_iterations = 0;
  std::string steady_method;
  bool irreducible = false;

  std::vector<GspnTransientRow> transient;
  double transient_truncation_error = 0.0;  ///< the largest error bound of the rows
  double uniformization_rate = 0.0;
  long long transient_iterations = 0;

  bool has_absorption = false;
  bool has_absorbing_states = false;
  double absorption_probability = 0.0;
  double mean_time_to_absorption = 0.0;  ///< infinite when absorption is not certain

  double explore_seconds = 0.0;
  double steady_seconds = 0.0;
  double transient_seconds = 0.0;
  std::size_t state_space_bytes = 0;
};

/// Applies `TRANSITION.rate=VALUE` (a number or a rate expression; makes the
/// transition timed) or `TRANSITION.weight=VALUE` (immediate weight) to @p net.
/// @throws std::invalid_argument (or RateExpressionError) naming what is wrong.
void ApplySetting(std::string_view setting, ComposedNet* net);

/// Parses every measure of @p request against @p net (to fail early).
/// @throws MeasureError.
std::vector<Measure> ParseMeasures(const ComposedNet& net, const std::vector<std::string>& specs);

/// Runs @p request on @p net.
/// @throws MeasureError, GspnError, std::invalid_argument, std::runtime_error.
GspnAnalysisReport AnalyzeGspn(const ComposedNet& net, const GspnAnalysisRequest& request);

}  // namespace petrel::cortex
