#pragma once
// The subcommands of pnet. Each registers its options on the CLI11 app and
// runs when chosen; `Run*` return the process exit code.

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>
#include <vector>

namespace petrel::pnet {

struct CheckOptions {
  std::vector<std::string> files;
  bool no_warnings = false;
};
void AddCheckCommand(CLI::App* app, CheckOptions* options);
int RunCheck(const CheckOptions& options);

struct ReachOptions {
  std::string file;
  bool json = false;
  std::uint64_t max_states = 0;
  bool open_predicates = false;
  bool progress = false;
  bool no_liveness = false;
  std::size_t deadlock_examples = 10;  ///< deadlock markings to print (0: all)
};
void AddReachCommand(CLI::App* app, ReachOptions* options);
int RunReach(const ReachOptions& options);

struct RenderOptions {
  std::string file;
  std::string format = "dot";
  std::string marking;
  std::string output;
  bool no_legend = false;
};
void AddRenderCommand(CLI::App* app, RenderOptions* options);
int RunRender(const RenderOptions& options);

struct ConvertOptions {
  std::string file;
  std::string dialect;  ///< "iso", "pipe2" or empty (the file's own)
  std::string level;    ///< --prefixes: the net's level, empty for none
  std::vector<std::string> net_dirs;
  std::string output;
};
void AddConvertCommand(CLI::App* app, ConvertOptions* options);
int RunConvert(const ConvertOptions& options);

struct RunOptions {
  std::string hierarchy;
  std::string script;
  double period_ms = 33.0;
  std::string level = "behavior_executor";
  int max_firings = 1000;
  bool all_places = false;
};
void AddRunCommand(CLI::App* app, RunOptions* options);
int RunRun(const RunOptions& options);

}  // namespace petrel::pnet
