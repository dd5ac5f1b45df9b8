#pragma once
/// @file
/// Discrete-event simulation of a GSPN: the same net `pnet solve` analyses
/// (immediate transitions with weights and priorities, timed transitions with
/// rates or rate expressions, single or infinite server, inhibitor arcs and
/// capacities), for models whose state space is too large to solve. Each
/// measure comes with a confidence interval: transient values at given times
/// from independent runs, long-run values by batch means. What
/// `pnet simulate` runs.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "petrel/cortex/analysis/net_composition.h"

namespace petrel::cortex {

struct SimulationProgress {
  long long runs_done = 0;
  long long runs = 0;
  double simulated = 0.0;  ///< simulated time so far, summed over the runs
  double total = 0.0;      ///< simulated time of the whole request
  std::uint64_t events = 0;
  double seconds = 0.0;
};

struct SimulationRequest {
  std::vector<std::string> measures;  ///< `NAME=EXPR` (see ParseMeasure())
  double until = 0.0;                 ///< each run's length in model time (> 0)
  /// Transient estimates at these times (each <= until); none: skipped.
  std::vector<double> times;
  /// Long-run estimates by batch means over [warmup, until] of every run.
  bool steady = false;
  long long runs = 10;       ///< independent replications (>= 1; >= 2 for a transient interval)
  std::uint64_t seed = 1;    ///< run r draws from a stream derived from (seed, r) alone
  double confidence = 0.95;  ///< of the two-sided Student-t intervals, in (0, 1)
  /// Model time discarded at the start of every run before the batches; a
  /// negative value means until / 10.
  double warmup = -1.0;
  int batches = 10;  ///< batches per run (>= 2 in all)
  int threads = 0;   ///< worker threads; 0: one per core
  /// Most immediate firings in a row (at one instant) before the run stops
  /// with an error: a loop of immediate transitions.
  long long max_immediate_chain = 1000000;
  /// Called from the calling thread about every `progress_period_ms`. Nullable.
  std::function<void(const SimulationProgress&)> progress;
  int progress_period_ms = 1000;
};

/// A mean with its confidence interval [mean - half_width, mean + half_width]
/// over `samples` observations (runs for a transient value, batches for a
/// long-run one).
struct Estimate {
  double mean = 0.0;
  double half_width = 0.0;  ///< infinite with one sample
  long long samples = 0;
};

struct SimulationReport {
  std::vector<std::string> measure_names;
  std::vector<double> times;
  /// transient[k][m]: measure m at times[k].
  std::vector<std::vector<Estimate>> transient;
  std::vector<Estimate> steady;  ///< one per measure, when requested
  long long runs = 0;
  std::uint64_t events = 0;  ///< timed firings, all runs
  std::uint64_t immediate_firings = 0;
  int threads = 0;
  double seconds = 0.0;
};

/// Simulates @p net (with its rates and weights as composed, and its settings
/// applied) as @p request says.
/// Results depend only on the request (seed, runs, batches), not on the
/// number of threads.
/// @throws MeasureError for a bad measure; std::invalid_argument for a bad
/// request (naming the field); GspnError when a run meets a loop of immediate
/// transitions, immediates whose weights are all 0, or a rate that is not a
/// finite number >= 0.
SimulationReport SimulateGspn(const ComposedNet& net, const SimulationRequest& request);

/// The two-sided Student-t quantile t_{(1 + confidence) / 2, dof}.
/// @pre dof >= 1 and 0 < confidence < 1.
double StudentQuantile(double confidence, long long dof);

}  // namespace petrel::cortex
