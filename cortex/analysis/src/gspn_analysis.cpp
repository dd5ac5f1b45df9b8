#include "petrel/cortex/analysis/gspn_analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <Eigen/Core>

#include "petrel/cortex/analysis/absorption.h"

namespace petrel::cortex {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

void ApplySetting(std::string_view setting, ComposedNet* net) {
  const std::size_t eq = setting.find('=');
  const std::size_t dot = setting.substr(0, eq).rfind('.');
  if (eq == std::string_view::npos || dot == std::string_view::npos) {
    throw std::invalid_argument("setting '" + std::string(setting) +
                                "' is not TRANSITION.rate=VALUE or TRANSITION.weight=VALUE");
  }
  const std::string_view name = setting.substr(0, dot);
  const std::string_view field = setting.substr(dot + 1, eq - dot - 1);
  const std::string value(setting.substr(eq + 1));
  const TransitionId t = net->FindTransition(name);
  if (field == "rate") {
    try {
      net->SetRate(t, net->ParseRate(t, value));
    } catch (const RateExpressionError& error) {
      throw std::invalid_argument(
          "setting '" + std::string(setting) + "': column " +
          std::to_string(eq + 1 + static_cast<std::size_t>(error.column())) + ": " + error.what());
    }
  } else if (field == "weight") {
    char* end = nullptr;
    const double w = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(w >= 0.0) || !std::isfinite(w)) {
      throw std::invalid_argument("setting '" + std::string(setting) + "': weight '" + value +
                                  "' is not a number >= 0");
    }
    if (net->net.transition(t).timed) {
      throw std::invalid_argument("setting '" + std::string(setting) + "': transition '" +
                                  std::string(name) + "' is timed (set its rate)");
    }
    net->SetWeight(t, w);
  } else {
    throw std::invalid_argument("setting '" + std::string(setting) + "': unknown field '" +
                                std::string(field) + "' (expected rate or weight)");
  }
}

std::vector<Measure> ParseMeasures(const ComposedNet& net, const std::vector<std::string>& specs) {
  std::vector<Measure> out;
  for (const std::string& spec : specs) {
    try {
      out.push_back(ParseMeasure(
          spec, [&](std::string_view n) { return net.FindPlace(n); },
          [&](std::string_view n) { return net.FindTransition(n); }));
    } catch (const MeasureError& error) {
      throw MeasureError("'" + spec + "': " + error.what(), error.column());
    }
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
      if (out[i].name == out.back().name) {
        throw MeasureError("measure name '" + out.back().name + "' is used twice", 1);
      }
    }
  }
  return out;
}

GspnAnalysisReport AnalyzeGspn(const ComposedNet& net, const GspnAnalysisRequest& request) {
  const std::vector<Measure> measures = ParseMeasures(net, request.measures);
  GspnAnalysisReport report;
  for (const Measure& m : measures) report.measure_names.push_back(m.name);

  auto start = std::chrono::steady_clock::now();
  const GspnStateSpace space = GspnStateSpace::Build(net.net, request.space);
  report.explore_seconds = Seconds(start);
  report.tangible_states = static_cast<std::uint64_t>(space.num_tangible());
  report.vanishing_states = space.num_vanishing();
  report.ctmc_edges = space.ctmc().num_edges();
  report.state_space_bytes = space.memory_bytes();
  for (double e : space.ctmc().exit_rates) report.max_exit_rate = std::max(report.max_exit_rate, e);

  std::vector<std::vector<double>> rewards;
  for (const Measure& m : measures) rewards.push_back(MeasureRewards(m, space));

  if (request.steady || request.absorption) {
    start = std::chrono::steady_clock::now();
    SteadyStateOptions options = request.steady_options;
    const bool iterative =
        options.method == SteadyStateMethod::kGaussSeidel ||
        (options.method == SteadyStateMethod::kAuto && space.num_tangible() > options.direct_limit);
    if (iterative && options.order.empty() && request.sweep_order != SweepOrderChoice::kExplored) {
      options.order = space.SweepOrder(request.sweep_order == SweepOrderChoice::kMarking);
    }
    const AbsorptionResult a = AnalyzeAbsorption(space.ctmc(), options);
    report.steady_seconds = Seconds(start);
    report.has_steady = request.steady;
    const auto n = static_cast<Eigen::Index>(a.long_run.probabilities.size());
    const Eigen::Map<const Eigen::VectorXd> pi(a.long_run.probabilities.data(), n);
    for (const std::vector<double>& r : rewards) {
      report.steady.push_back(pi.dot(Eigen::Map<const Eigen::VectorXd>(r.data(), n)));
    }
    report.residual = a.long_run.residual;
    report.steady_iterations = a.long_run.iterations;
    report.steady_method = a.long_run.method;
    report.irreducible = a.long_run.irreducible;
    report.has_absorption = request.absorption;
    report.has_absorbing_states = a.has_absorbing_states;
    report.absorption_probability = a.probability;
    report.mean_time_to_absorption = a.mean_time;
  }
  if (!request.times.empty()) {
    start = std::chrono::steady_clock::now();
    const TransientResult t =
        SolveTransient(space.ctmc(), request.times, rewards, request.transient_options);
    report.transient_seconds = Seconds(start);
    report.uniformization_rate = t.uniformization_rate;
    report.transient_iterations = t.iterations;
    for (const TransientPoint& p : t.points) {
      report.transient.push_back({p.time, p.values, p.error_bound});
      report.transient_truncation_error =
          std::max(report.transient_truncation_error, p.error_bound);
    }
  }
  return report;
}

}  // namespace petrel::cortex
