// `pnet simulate`: discrete-event simulation of the GSPN composed from the
// given PNML files, each measure with a confidence interval (docs/gspn.md).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "gspn_commands.h"
#include "gspn_options.h"
#include "petrel/cortex/analysis/gspn_simulation.h"
#include "petrel/services/log.h"

namespace petrel::pnet {
namespace {

using Json = nlohmann::ordered_json;

struct SimulateOptions {
  GspnCliOptions common;  // files, settings, json, quiet, transient, steady, measures
  cortex::SimulationRequest request;
};

Json EstimateJson(const cortex::Estimate& e) {
  Json j;
  j["mean"] = e.mean;
  j["half_width"] = std::isfinite(e.half_width) ? Json(e.half_width) : Json(nullptr);
  j["samples"] = e.samples;
  return j;
}

Json ReportJson(const cortex::SimulationReport& r, const cortex::SimulationRequest& q) {
  Json j;
  j["runs"] = r.runs;
  j["until"] = q.until;
  j["seed"] = q.seed;
  j["confidence"] = q.confidence;
  if (!r.steady.empty()) {
    Json steady = Json::object();
    for (std::size_t i = 0; i < r.measure_names.size(); ++i) {
      steady[r.measure_names[i]] = EstimateJson(r.steady[i]);
    }
    j["steady"] = steady;
    j["warmup"] = q.warmup < 0 ? q.until / 10 : q.warmup;
    j["batches_per_run"] = q.batches;
  }
  if (!r.times.empty()) {
    Json rows = Json::array();
    for (std::size_t k = 0; k < r.times.size(); ++k) {
      Json row;
      row["t"] = r.times[k];
      for (std::size_t i = 0; i < r.measure_names.size(); ++i) {
        row[r.measure_names[i]] = EstimateJson(r.transient[k][i]);
      }
      rows.push_back(row);
    }
    j["transient"] = rows;
  }
  j["events"] = r.events;
  j["immediate_firings"] = r.immediate_firings;
  j["threads"] = r.threads;
  j["seconds"] = r.seconds;
  return j;
}

void PrintEstimate(const std::string& name, const cortex::Estimate& e) {
  const double relative = e.mean != 0.0 ? e.half_width / std::abs(e.mean) : 0.0;
  std::printf("  %-20s %.10g +- %.3g (%.2g %%, %lld samples)\n", name.c_str(), e.mean, e.half_width,
              100.0 * relative, e.samples);
}

void PrintText(const cortex::SimulationReport& r, const cortex::SimulationRequest& q) {
  std::printf("runs              %lld of model time %g, seed %llu, %d threads\n", r.runs, q.until,
              static_cast<unsigned long long>(q.seed), r.threads);
  std::printf("events            %llu timed, %llu immediate firings, %.3f s\n",
              static_cast<unsigned long long>(r.events),
              static_cast<unsigned long long>(r.immediate_firings), r.seconds);
  if (!r.steady.empty()) {
    std::printf("long run (batch means, %g%% intervals)\n", 100.0 * q.confidence);
    for (std::size_t i = 0; i < r.measure_names.size(); ++i) {
      PrintEstimate(r.measure_names[i], r.steady[i]);
    }
  }
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    std::printf("t = %g (over the runs, %g%% intervals)\n", r.times[k], 100.0 * q.confidence);
    for (std::size_t i = 0; i < r.measure_names.size(); ++i) {
      PrintEstimate(r.measure_names[i], r.transient[k][i]);
    }
  }
}

}  // namespace

CLI::App* AddSimulateCommand(CLI::App* pnet) {
  auto options = std::make_shared<SimulateOptions>();
  GspnCliOptions& common = options->common;
  cortex::SimulationRequest& request = options->request;
  CLI::App* app = pnet->add_subcommand(
      "simulate", "discrete-event simulation of a GSPN with confidence intervals (docs/gspn.md)");
  app->add_option("files", common.files, "PNML files composed into one GSPN (docs/gspn.md)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--set", common.settings,
                  "TRANSITION.rate=VALUE or TRANSITION.weight=VALUE; repeatable");
  app->add_option("--measure", common.measures,
                  "NAME=EXPR as for solve: tokens(P), prob(...), throughput(T); repeatable")
      ->required();
  app->add_option("--until", request.until, "model time of each run")->required();
  app->add_option("--runs", request.runs, "independent runs (replications)")
      ->check(CLI::PositiveNumber);
  app->add_option("--seed", request.seed, "run r draws from a stream of (seed, r) alone");
  app->add_option("--transient", common.transient,
                  "estimate the measures at times T1,T2,... or START:STEP:END (<= --until)");
  app->add_flag("--steady", common.steady,
                "long-run values by batch means (the default without --transient)");
  app->add_option("--confidence", request.confidence, "level of the intervals, in (0, 1)");
  app->add_option("--warmup", request.warmup,
                  "model time dropped at the start of each run "
                  "before the batches (default: until / 10)");
  app->add_option("--batches", request.batches, "batches per run for the long-run values")
      ->check(CLI::PositiveNumber);
  app->add_option("--threads", request.threads, "worker threads (default: one per core)");
  app->add_flag("--json", common.json, "print the results as one JSON object");
  app->add_flag("--quiet", common.quiet, "no progress lines in the log (stderr)");
  app->callback([options] {
    const int code = RunReportingErrors("simulate", [&] {
      cortex::SimulationRequest q = options->request;
      const GspnCliOptions& o = options->common;
      q.measures = o.measures;
      if (!o.transient.empty()) q.times = ParseTimes(o.transient);
      q.steady = o.steady || q.times.empty();
      std::optional<services::Progress> progress;
      if (!o.quiet) {
        q.progress = [&progress](const cortex::SimulationProgress& p) {
          if (!progress) progress.emplace("simulate: thousandths of the model time", 1000);
          char detail[96];
          std::snprintf(detail, sizeof detail, "%lld of %lld runs done", p.runs_done, p.runs);
          progress->Update(static_cast<std::uint64_t>(1000.0 * p.simulated / p.total), detail);
        };
      }
      const cortex::ComposedNet net = LoadComposed(o);
      const cortex::SimulationReport report = cortex::SimulateGspn(net, q);
      if (progress) progress->Finish(1000);
      if (o.json) {
        std::cout << ReportJson(report, q).dump(2) << "\n";
      } else {
        PrintText(report, q);
      }
      return 0;
    });
    if (code != 0) throw CLI::RuntimeError(code);
  });
  return app;
}

}  // namespace petrel::pnet
