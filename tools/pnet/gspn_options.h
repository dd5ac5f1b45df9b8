#pragma once
// Options and output shared by pnet's GSPN subcommands.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "petrel/cortex/analysis/gspn_analysis.h"

namespace petrel::pnet {

/// What the user asked for, as given on the command line.
struct GspnCliOptions {
  std::vector<std::string> files;
  bool steady = false;
  std::string transient;  ///< "T1,T2,..." or "START:STEP:END"
  bool absorption = false;
  std::vector<std::string> measures;
  std::vector<std::string> settings;
  bool json = false;
  bool quiet = false;
  std::string method = "auto";
  double tolerance = 1e-10;
  double omega = 1.0;
  long long max_iterations = 100000;
  int sweep_threads = 1;
  std::string sweep_order = "auto";
  double epsilon = 1e-10;
  unsigned long long max_states = 0;
};

/// Adds the options every GSPN subcommand takes (files, settings, numerics).
void AddCommonOptions(CLI::App* app, GspnCliOptions* options);

/// "1,2.5,10" or "0:0.5:20" (both ends included). @throws std::invalid_argument.
std::vector<double> ParseTimes(const std::string& text);

/// Builds the request (numerics, progress reporting on stderr) from @p options.
/// @throws std::invalid_argument on a bad option value.
cortex::GspnAnalysisRequest MakeRequest(const GspnCliOptions& options);

/// Reads, composes and applies the --set settings.
cortex::ComposedNet LoadComposed(const GspnCliOptions& options);

/// Runs @p body, printing any error the way pnet does (`pnet CMD: error: ...`,
/// every PNML diagnostic on its own line); returns the exit code.
int RunReportingErrors(const char* command, const std::function<int()>& body);

}  // namespace petrel::pnet
