// pnet convert FILE [--to iso|pipe2] [--prefixes LEVEL [--nets DIR]...]: rewrites
// a net in the other PNML dialect (or the same one, normalised), keeping ids,
// labels and drawing; with --prefixes, also from the thesis' `action.` at
// every level to `role.` / `behavior.` (docs/nets.md, "Prefixes").

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "commands.h"
#include "petrel/cortex/level_prefixes.h"
#include "petrel/cortex/net_library.h"
#include "petrel/cortex/pnml.h"

namespace petrel::pnet {

void AddConvertCommand(CLI::App* app, ConvertOptions* options) {
  CLI::App* cmd = app->add_subcommand(
      "convert", "Write a net as ISO PNML or PIPE2 PNML, or in the level prefixes");
  cmd->add_option("file", options->file, "PNML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--to", options->dialect, "iso or pipe2 (default: the file's own)")
      ->check(CLI::IsMember({"iso", "pipe2"}));
  cmd->add_option("--prefixes", options->level,
                  "the net's level (team_organizer, behavior_coordinator, behavior_executor): "
                  "its action places that run nets become role. or behavior. places")
      ->check(CLI::IsMember({"team_organizer", "behavior_coordinator", "behavior_executor"}));
  cmd->add_option("--nets", options->net_dirs,
                  "where the nets it runs are (default: the file's directory); repeatable");
  cmd->add_option("-o,--output", options->output, "Write here instead of stdout");
}

int RunConvert(const ConvertOptions& options) {
  cortex::PnmlDocument doc = cortex::ReadPnmlFile(options.file);
  const cortex::PnmlDialect dialect = options.dialect.empty()    ? doc.dialect
                                      : options.dialect == "iso" ? cortex::PnmlDialect::kIso
                                                                 : cortex::PnmlDialect::kPipe2;
  if (!options.level.empty()) {
    std::vector<std::string> dirs = options.net_dirs;
    if (dirs.empty()) {
      const std::filesystem::path parent = std::filesystem::path(options.file).parent_path();
      dirs.push_back(parent.empty() ? "." : parent.string());
    }
    const cortex::DirectoryNetLibrary library(dirs);
    const auto changes = cortex::ConvertToLevelPrefixes(
        &doc.net, *cortex::ParseLevel(options.level),
        [&](const std::string& name) { return library.Load(name).has_value(); });
    for (const cortex::PrefixChange& c : changes) {
      spdlog::info("convert: {}: place {} '{}' -> '{}'", options.file, c.place_id, c.from, c.to);
    }
    spdlog::info("convert: {}: {} place(s) renamed", options.file, changes.size());
  }
  if (options.output.empty()) {
    std::cout << cortex::WritePnml(doc.net, dialect);
  } else {
    cortex::WritePnmlFile(doc.net, options.output, dialect);
  }
  return 0;
}

}  // namespace petrel::pnet
