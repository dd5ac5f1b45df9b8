// `pnet solve`: the steady-state, transient and absorption analysis of the
// GSPN composed from the given PNML files (docs/gspn.md).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "gspn_commands.h"
#include "gspn_options.h"

namespace petrel::pnet {
namespace {

using Json = nlohmann::ordered_json;

Json Number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json ReportJson(const cortex::GspnAnalysisReport& r, const GspnCliOptions& o) {
  Json j;
  j["tangible_states"] = r.tangible_states;
  j["vanishing_states"] = r.vanishing_states;
  j["ctmc_edges"] = r.ctmc_edges;
  if (r.has_steady) {
    Json steady = Json::object();
    for (std::size_t i = 0; i < r.measure_names.size(); ++i) {
      steady[r.measure_names[i]] = Number(r.steady[i]);
    }
    j["steady"] = steady;
  }
  if (r.has_steady || r.has_absorption) {
    j["residual"] = r.residual;
    j["max_exit_rate"] = r.max_exit_rate;
    j["method"] = r.steady_method;
    j["iterations"] = r.steady_iterations;
  }
  if (!o.transient.empty()) {
    Json rows = Json::array();
    for (const cortex::GspnTransientRow& row : r.transient) {
      Json e;
      e["t"] = row.time;
      for (std::size_t i = 0; i < r.measure_names.size(); ++i) {
        e[r.measure_names[i]] = Number(row.values[i]);
      }
      rows.push_back(e);
    }
    j["transient"] = rows;
    j["transient_truncation_error"] = r.transient_truncation_error;
    j["uniformization_rate"] = r.uniformization_rate;
  }
  if (r.has_absorption) {
    j["mean_time_to_absorption"] = Number(r.mean_time_to_absorption);
    j["absorption_probability"] = r.absorption_probability;
  }
  j["seconds"] = {{"explore", r.explore_seconds},
                  {"steady", r.steady_seconds},
                  {"transient", r.transient_seconds}};
  return j;
}

void PrintText(const cortex::GspnAnalysisReport& r, const GspnCliOptions& o) {
  std::printf("tangible states   %llu\n", static_cast<unsigned long long>(r.tangible_states));
  std::printf("vanishing states  %llu\n", static_cast<unsigned long long>(r.vanishing_states));
  std::printf("ctmc edges        %lld\n", r.ctmc_edges);
  std::printf("explored in       %.3f s\n", r.explore_seconds);
  if (r.has_steady || r.has_absorption) {
    std::printf("long run          %s, %lld sweeps, residual ||pi Q||_inf = %.3g, %.3f s\n",
                r.steady_method.c_str(), r.steady_iterations, r.residual, r.steady_seconds);
  }
  if (r.has_steady) {
    std::printf("steady state\n");
    for (std::size_t i = 0; i < r.measure_names.size(); ++i) {
      std::printf("  %-20s %.12g\n", r.measure_names[i].c_str(), r.steady[i]);
    }
  }
  if (!o.transient.empty()) {
    std::printf("transient (uniformization rate %.6g, %lld products, error <= %.3g, %.3f s)\n",
                r.uniformization_rate, r.transient_iterations, r.transient_truncation_error,
                r.transient_seconds);
    std::printf("  %-12s", "t");
    for (const std::string& n : r.measure_names) std::printf(" %20s", n.c_str());
    std::printf("\n");
    for (const cortex::GspnTransientRow& row : r.transient) {
      std::printf("  %-12.6g", row.time);
      for (double v : row.values) std::printf(" %20.12g", v);
      std::printf("\n");
    }
  }
  if (r.has_absorption) {
    if (!r.has_absorbing_states) {
      std::printf("absorption        no absorbing state (every marking has a timed exit)\n");
    } else if (std::isfinite(r.mean_time_to_absorption)) {
      std::printf("absorption        certain; mean time %.12g\n", r.mean_time_to_absorption);
    } else {
      std::printf("absorption        probability %.12g (not certain: the mean time is infinite)\n",
                  r.absorption_probability);
    }
  }
}

}  // namespace

CLI::App* AddSolveCommand(CLI::App* pnet) {
  auto options = std::make_shared<GspnCliOptions>();
  CLI::App* app = pnet->add_subcommand(
      "solve", "steady-state, transient and absorption analysis of a GSPN (docs/gspn.md)");
  AddCommonOptions(app, options.get());
  app->add_flag("--steady", options->steady, "long-run (steady-state) values of the measures");
  app->add_option("--transient", options->transient,
                  "the measures at times T1,T2,... or START:STEP:END");
  app->add_flag("--absorption", options->absorption,
                "mean time to absorption from the initial marking");
  app->add_option("--measure", options->measures,
                  "NAME=EXPR with EXPR tokens(P), prob(P==k && Q>=j ...) or throughput(T); "
                  "repeatable");
  app->callback([options] {
    const int code = RunReportingErrors("solve", [&] {
      const GspnCliOptions& o = *options;
      if (!o.steady && o.transient.empty() && !o.absorption) {
        throw std::invalid_argument("nothing to do: give --steady, --transient or --absorption");
      }
      const cortex::GspnAnalysisRequest request = MakeRequest(o);
      const cortex::ComposedNet net = LoadComposed(o);
      const cortex::GspnAnalysisReport report = cortex::AnalyzeGspn(net, request);
      if (o.json) {
        std::cout << ReportJson(report, o).dump(2) << "\n";
      } else {
        PrintText(report, o);
      }
      return 0;
    });
    if (code != 0) throw CLI::RuntimeError(code);
  });
  return app;
}

}  // namespace petrel::pnet
