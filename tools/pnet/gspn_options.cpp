#include "gspn_options.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "petrel/cortex/diagnostic.h"
#include "petrel/cortex/rate_expression.h"
#include "progress.h"

namespace petrel::pnet {

void AddCommonOptions(CLI::App* app, GspnCliOptions* o) {
  app->add_option("files", o->files, "PNML files composed into one GSPN (docs/gspn.md)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--set", o->settings,
                  "TRANSITION.rate=VALUE (a number or a rate expression) or "
                  "TRANSITION.weight=VALUE; repeatable");
  app->add_flag("--json", o->json, "print the results as one JSON object");
  app->add_flag("--quiet", o->quiet, "no progress lines in the log (stderr)");
  app->add_option("--method", o->method, "steady state: auto, direct, gauss-seidel or sor")
      ->check(CLI::IsMember({"auto", "direct", "gauss-seidel", "sor"}));
  app->add_option("--tolerance", o->tolerance,
                  "steady state: stop when a sweep changes no probability by more than this "
                  "(relative) and ||pi Q||_inf <= this * the largest exit rate");
  app->add_option("--omega", o->omega, "SOR relaxation factor in (0, 2) (with --method sor)");
  app->add_option("--max-iterations", o->max_iterations, "iterative solvers: most sweeps");
  app->add_option("--sweep-threads", o->sweep_threads,
                  "steady state: threads sweeping chains of 100 000 states or more, each its "
                  "block of states (default 1; 0: two, or one on a single core)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--sweep-order", o->sweep_order,
                  "steady state: the order of the sweeps: auto (by marking where the chain "
                  "leads forward in it), explored or marking")
      ->check(CLI::IsMember({"auto", "explored", "marking"}));
  app->add_option("--epsilon", o->epsilon,
                  "transient: bound on the 1-norm truncation error of each pi(t)");
  app->add_option("--max-states", o->max_states, "fail beyond this many tangible markings");
}

std::vector<double> ParseTimes(const std::string& text) {
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !(v >= 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument("--transient: '" + s + "' is not a time >= 0");
    }
    return v;
  };
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
    if (parts.size() != 3) {
      throw std::invalid_argument("--transient: '" + text + "' is not START:STEP:END");
    }
    const double start = number(parts[0]);
    const double step = number(parts[1]);
    const double end = number(parts[2]);
    if (!(step > 0.0) || end < start) {
      throw std::invalid_argument("--transient: '" + text + "' needs STEP > 0 and END >= START");
    }
    const auto count = static_cast<long long>(std::floor((end - start) / step + 1e-9));
    if (count > 100000) throw std::invalid_argument("--transient: more than 100000 times");
    for (long long k = 0; k <= count; ++k) out.push_back(start + static_cast<double>(k) * step);
    return out;
  }
  std::stringstream in(text);
  for (std::string p; std::getline(in, p, ',');) out.push_back(number(p));
  if (out.empty()) throw std::invalid_argument("--transient: no times given");
  return out;
}

cortex::GspnAnalysisRequest MakeRequest(const GspnCliOptions& o) {
  cortex::GspnAnalysisRequest r;
  r.steady = o.steady;
  r.absorption = o.absorption;
  if (!o.transient.empty()) r.times = ParseTimes(o.transient);
  r.measures = o.measures;
  r.space.max_states = o.max_states;
  if (o.method == "direct") r.steady_options.method = cortex::SteadyStateMethod::kDirect;
  if (o.method == "gauss-seidel" || o.method == "sor") {
    r.steady_options.method = cortex::SteadyStateMethod::kGaussSeidel;
  }
  if (!(o.tolerance > 0.0)) throw std::invalid_argument("--tolerance must be > 0");
  if (!(o.omega > 0.0 && o.omega < 2.0)) throw std::invalid_argument("--omega must be in (0, 2)");
  if (!(o.epsilon > 0.0 && o.epsilon < 1.0)) {
    throw std::invalid_argument("--epsilon must be in (0, 1)");
  }
  r.steady_options.tolerance = o.tolerance;
  r.steady_options.omega = o.method == "sor" && o.omega == 1.0 ? 1.2 : o.omega;
  r.steady_options.max_iterations = o.max_iterations;
  r.steady_options.threads = o.sweep_threads;
  if (o.sweep_order == "explored") r.sweep_order = cortex::SweepOrderChoice::kExplored;
  if (o.sweep_order == "marking") r.sweep_order = cortex::SweepOrderChoice::kMarking;
  r.transient_options.epsilon = o.epsilon;
  // A method that stalls or is abandoned is said even under --quiet.
  r.steady_options.notice = [](const std::string& what) { spdlog::warn("steady state: {}", what); };
  // Progress in the log for long runs (progress.h); --quiet: none.
  if (!o.quiet) {
    r.space.progress = StateSpaceReporter();
    r.steady_options.progress = SolverReporter(r.steady_options.tolerance);
    r.transient_options.progress = SolverReporter(r.steady_options.tolerance);
  }
  return r;
}

cortex::ComposedNet LoadComposed(const GspnCliOptions& o) {
  cortex::ComposedNet net = cortex::ComposeFiles(o.files);
  for (const std::string& s : o.settings) cortex::ApplySetting(s, &net);
  return net;
}

int RunReportingErrors(const char* command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const cortex::LoadError& e) {
    for (const cortex::Diagnostic& d : e.diagnostics()) std::cerr << d.ToString() << "\n";
    return 1;
  } catch (const cortex::MeasureError& e) {
    spdlog::error("{}: --measure: {}", command, e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", command, e.what());
    return 1;
  }
}

}  // namespace petrel::pnet
