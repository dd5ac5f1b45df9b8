// pnet render FILE: a Graphviz drawing (dot text, or svg through `dot`).

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "commands.h"
#include "petrel/cortex/dot_writer.h"
#include "petrel/cortex/pnml.h"
#include "petrel/tools/dot_svg.h"

namespace petrel::pnet {

void AddRenderCommand(CLI::App* app, RenderOptions* options) {
  CLI::App* cmd = app->add_subcommand("render", "Draw a net with Graphviz, kinds shown");
  cmd->add_option("file", options->file, "PNML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--format", options->format, "dot or svg")->check(CLI::IsMember({"dot", "svg"}));
  cmd->add_option("--marking", options->marking,
                  "Tokens to draw: a file, or place=k,... (places not named are empty; "
                  "default: the initial marking)");
  cmd->add_option("-o,--output", options->output, "Write here instead of stdout");
  cmd->add_flag("--no-legend", options->no_legend, "Leave out the legend");
}

int RunRender(const RenderOptions& options) {
  const cortex::PnmlDocument doc = cortex::ReadPnmlFile(options.file);
  std::optional<cortex::Marking> marking;
  if (!options.marking.empty()) {
    std::string text = options.marking;
    if (std::ifstream file(options.marking); file) {
      std::ostringstream content;
      content << file.rdbuf();
      text = content.str();
    }
    marking = cortex::ParseMarking(doc.net, text);
  }
  cortex::DotOptions dot;
  dot.marking = marking ? &*marking : nullptr;
  dot.legend = !options.no_legend;
  std::string out = cortex::WriteDot(doc.net, dot);
  if (options.format == "svg") out = tools::DotToSvg(out);
  if (options.output.empty()) {
    std::cout << out;
  } else {
    std::ofstream file(options.output, std::ios::binary);
    file << out;
    if (!file) throw std::runtime_error("cannot write " + options.output);
  }
  return 0;
}

}  // namespace petrel::pnet
