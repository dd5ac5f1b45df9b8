// pnet reach FILE: the explicit reachability graph, as text or JSON.

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "petrel/cortex/pnml.h"
#include "petrel/cortex/reachability.h"
#include "progress.h"

namespace petrel::pnet {
namespace {

using nlohmann::ordered_json;

ordered_json MarkingJson(const cortex::PetriNet& net, const cortex::Marking& m) {
  ordered_json out = ordered_json::object();
  for (int p = 0; p < net.num_places(); ++p) {
    const int k = m[cortex::PlaceId(p)];
    if (k > 0) out[net.place(cortex::PlaceId(p)).name] = k;
  }
  return out;
}

}  // namespace

void AddReachCommand(CLI::App* app, ReachOptions* options) {
  CLI::App* cmd = app->add_subcommand("reach", "Explore the reachability graph of a net");
  cmd->add_option("file", options->file, "PNML file")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", options->json, "Print the result as JSON");
  cmd->add_option("--max-states", options->max_states, "Stop after this many states (0: none)");
  cmd->add_flag("--open-predicates", options->open_predicates,
                "Let every predicate pair flip at any moment (verifies a behaviour net alone)");
  cmd->add_flag("--progress", options->progress,
                "Report progress in the log (stderr, info; after 5 s, every 5 s): the default "
                "when stderr is a terminal");
  cmd->add_flag("--no-liveness", options->no_liveness, "Skip the liveness pass");
  cmd->add_option("--deadlock-examples", options->deadlock_examples,
                  "How many deadlock markings to print (0: all; default 10)");
}

int RunReach(const ReachOptions& options) {
  const cortex::PnmlDocument doc = cortex::ReadPnmlFile(options.file);
  const cortex::PetriNet& net = doc.net;
  cortex::ReachabilityOptions reach;
  reach.max_states = options.max_states;
  reach.open_predicates = options.open_predicates;
  reach.check_liveness = !options.no_liveness;
  reach.max_deadlock_examples = options.deadlock_examples == 0
                                    ? std::numeric_limits<std::size_t>::max()
                                    : options.deadlock_examples;
  if (options.progress || isatty(fileno(stderr)) != 0) {
    reach.progress = ReachabilityReporter();
    reach.progress_period_ms = 200;
  }
  const cortex::ReachabilityResult r = cortex::ExploreReachability(net, reach);

  std::vector<std::string> dead;
  for (cortex::TransitionId t : r.dead_transitions) dead.push_back(net.transition(t).name);
  std::vector<std::string> unmarked;
  for (cortex::PlaceId p : r.never_marked_places) unmarked.push_back(net.place(p).name);
  if (options.json) {
    ordered_json out;
    out["states"] = r.states;
    out["firings"] = r.firings;
    out["edges"] = r.edges;
    ordered_json examples = ordered_json::array();
    for (const cortex::Marking& m : r.deadlock_examples) examples.push_back(MarkingJson(net, m));
    out["deadlocks"] = {{"count", r.deadlocks}, {"examples", examples}};
    out["max_tokens_in_place"] = r.max_tokens_in_place;
    out["max_tokens_per_marking"] = r.max_tokens_per_marking;
    out["safe"] = r.safe;
    out["dead_transitions"] = dead;
    out["live"] = r.live ? ordered_json(*r.live) : ordered_json(nullptr);
    out["complete"] = r.complete;
    out["never_marked_places"] = unmarked;
    if (options.open_predicates) out["environment_moves"] = r.environment_moves;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << options.file << ":" << (r.complete ? "" : " (incomplete: state limit reached)")
            << "\n"
            << "  states                  " << r.states << "\n"
            << "  firings                 " << r.firings << "\n"
            << "  edges                   " << r.edges << "\n";
  if (options.open_predicates) {
    std::cout << "  environment moves       " << r.environment_moves << "\n";
  }
  std::cout << "  deadlocks               " << r.deadlocks << "\n";
  for (const cortex::Marking& m : r.deadlock_examples) {
    std::cout << "    " << cortex::FormatMarking(net, m) << "\n";
  }
  std::cout << "  max tokens in a place   " << r.max_tokens_in_place << "\n"
            << "  max tokens in a marking " << r.max_tokens_per_marking << "\n"
            << "  safe                    " << (r.safe ? "yes" : "no") << "\n"
            << "  live                    " << (r.live ? (*r.live ? "yes" : "no") : "unknown")
            << "\n"
            << "  dead transitions        " << (dead.empty() ? "none" : "") << "\n";
  for (const std::string& t : dead) std::cout << "    " << t << "\n";
  std::cout << "  never marked places     " << (unmarked.empty() ? "none" : "") << "\n";
  for (const std::string& p : unmarked) std::cout << "    " << p << "\n";
  return 0;
}

}  // namespace petrel::pnet
