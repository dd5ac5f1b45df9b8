// `pnet sensitivity`: ranks the action models of a composed GSPN by how much
// scaling their success rates moves a measure (docs/gspn.md).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "gspn_commands.h"
#include "gspn_options.h"
#include "petrel/cortex/analysis/sensitivity.h"

namespace petrel::pnet {
namespace {

struct SensitivityOptions {
  GspnCliOptions common;
  std::string measure;
  double factor = 1.5;
  std::vector<std::string> groups;
  bool no_actions = false;
};

}  // namespace

CLI::App* AddSensitivityCommand(CLI::App* pnet) {
  auto options = std::make_shared<SensitivityOptions>();
  CLI::App* app = pnet->add_subcommand(
      "sensitivity",
      "rank the action models by the effect of scaling their success rates on a measure");
  AddCommonOptions(app, &options->common);
  app->add_option("--measure", options->measure,
                  "NAME=EXPR, as for solve (without it, with --absorption: the mean time to "
                  "absorption)");
  app->add_option("--transient", options->common.transient, "evaluate the measure at time T");
  app->add_flag("--steady", options->common.steady, "evaluate the measure in the long run");
  app->add_flag("--absorption", options->common.absorption,
                "rank by the mean time to absorption (when no --measure)");
  app->add_option("--factor", options->factor,
                  "multiply each group's rates by this (default 1.5: a 50 % improvement)");
  app->add_option("--group", options->groups,
                  "NAME=T1,T2,... an extra group of timed transitions; '/T' divides T's rate "
                  "(a failure rate lowered); repeatable");
  app->add_flag("--no-actions", options->no_actions,
                "rank only the --group groups, not the action models");
  app->callback([options] {
    const int code = RunReportingErrors("sensitivity", [&] {
      SensitivityOptions& o = *options;
      if (!o.measure.empty()) o.common.measures = {o.measure};
      const int modes = (o.common.transient.empty() ? 0 : 1) + (o.common.steady ? 1 : 0) +
                        (o.measure.empty() && o.common.absorption ? 1 : 0);
      if (modes != 1) {
        throw std::invalid_argument(
            "give exactly one of --transient T or --steady with --measure, or --absorption alone");
      }
      const cortex::GspnAnalysisRequest request = MakeRequest(o.common);
      const cortex::ComposedNet net = LoadComposed(o.common);
      std::vector<cortex::SensitivityGroup> groups;
      if (!o.no_actions) groups = cortex::ActionModelGroups(net);
      for (const std::string& g : o.groups) groups.push_back(cortex::ParseSensitivityGroup(net, g));
      if (groups.empty()) {
        throw std::invalid_argument(
            "no action model (a net reading action.X as running "
            "condition) and no --group to rank");
      }
      const cortex::SensitivityResult r =
          cortex::AnalyzeSensitivity(net, request, groups, o.factor);
      if (o.common.json) {
        nlohmann::ordered_json j;
        j["measure"] = r.measure;
        j["factor"] = o.factor;
        j["base"] = r.base;
        j["ranking"] = nlohmann::ordered_json::array();
        for (const cortex::SensitivityRow& row : r.rows) {
          j["ranking"].push_back({{"group", row.group},
                                  {"transitions", row.transitions},
                                  {"value", row.value},
                                  {"change", row.change},
                                  {"relative_change", row.relative}});
        }
        std::cout << j.dump(2) << "\n";
        return 0;
      }
      std::printf("%s = %.12g; rates scaled by %g:\n", r.measure.c_str(), r.base, o.factor);
      std::printf("%4s  %-36s %5s %16s %14s %10s\n", "rank", "group", "rates", "value", "change",
                  "relative");
      int rank = 0;
      for (const cortex::SensitivityRow& row : r.rows) {
        std::printf("%4d  %-36s %5d %16.10g %+14.6g %+9.3f%%\n", ++rank, row.group.c_str(),
                    row.transitions, row.value, row.change, 100.0 * row.relative);
      }
      return 0;
    });
    if (code != 0) throw CLI::RuntimeError(code);
  });
  return app;
}

}  // namespace petrel::pnet
