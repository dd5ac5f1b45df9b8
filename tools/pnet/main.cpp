// pnet: the Petri net tool of Petrel. See docs/cortex.md ("The pnet tool").

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include <iostream>

#include "commands.h"
#include "gspn_commands.h"
#include "petrel/cortex/diagnostic.h"
#include "petrel/services/log.h"

int main(int argc, char** argv) {
  using namespace petrel::pnet;
  petrel::services::InitLogging("pnet");
  CLI::App app{"pnet: check, explore, draw and run Petri nets (PNML, ISO or PIPE2)"};
  app.require_subcommand(1);
  // --log-level before or after the subcommand: subcommands made after this
  // hand options they do not know to the main app.
  app.fallthrough();
  petrel::services::AddLogOptions(&app);
  CheckOptions check;
  ReachOptions reach;
  RenderOptions render;
  RunOptions run;
  ConvertOptions convert;
  AddCheckCommand(&app, &check);
  AddReachCommand(&app, &reach);
  AddRenderCommand(&app, &render);
  AddRunCommand(&app, &run);
  AddConvertCommand(&app, &convert);
  AddSolveCommand(&app);  // solve, sensitivity and simulate run from their callbacks
  AddSensitivityCommand(&app);
  AddSimulateCommand(&app);
  CLI11_PARSE(app, argc, argv);
  if (app.got_subcommand("solve") || app.got_subcommand("sensitivity") ||
      app.got_subcommand("simulate")) {
    return 0;
  }
  try {
    if (app.got_subcommand("check")) return RunCheck(check);
    if (app.got_subcommand("reach")) return RunReach(reach);
    if (app.got_subcommand("render")) return RunRender(render);
    if (app.got_subcommand("run")) return RunRun(run);
    if (app.got_subcommand("convert")) return RunConvert(convert);
  } catch (const petrel::cortex::LoadError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 2;
}
