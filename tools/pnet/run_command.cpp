// pnet run HIERARCHY --script FILE: runs a hierarchy (a manifest, or one net
// on its own) tick by tick with predicate values and events from a script,
// printing what fires, starts and stops and what is marked after each tick.

#include <iomanip>
#include <iostream>
#include <map>
#include <set>

#include "commands.h"
#include "petrel/cortex/hierarchy_executor.h"
#include "petrel/cortex/tick_script.h"
#include "trace_observer.h"

namespace petrel::pnet {
namespace {

// Actions in a scripted run do nothing: the trace shows when they start and
// stop, and the script plays their effects (predicates, events).
class ScriptedAction final : public cortex::PrimitiveAction {
 public:
  void Start(cortex::ActionContext&) override {}
  void Step(cortex::ActionContext&) override {}
  void Stop(cortex::ActionContext&) override {}
};

bool EndsWith(const std::string& s, const std::string& ext) {
  return s.size() >= ext.size() && s.compare(s.size() - ext.size(), ext.size(), ext) == 0;
}

cortex::HierarchyManifest ManifestFor(const RunOptions& options) {
  const std::string& h = options.hierarchy;
  if (EndsWith(h, ".yaml") || EndsWith(h, ".yml")) return cortex::ReadHierarchyManifest(h);
  // One net on its own: its directory holds the nets it names.
  cortex::HierarchyManifest m;
  const std::size_t slash = h.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : h.substr(0, slash);
  std::string stem = h.substr(slash == std::string::npos ? 0 : slash + 1);
  stem = stem.substr(0, stem.rfind('.'));
  m.root = stem;
  m.net_directories = {dir};
  m.files[stem] = h;
  m.source = h;
  const std::optional<cortex::Level> level = cortex::ParseLevel(options.level);
  if (!level) throw std::invalid_argument("unknown level '" + options.level + "'");
  m.root_level = *level;
  return m;
}

}  // namespace

void AddRunCommand(CLI::App* app, RunOptions* options) {
  CLI::App* cmd = app->add_subcommand(
      "run", "Run a hierarchy (manifest .yaml) or a single net tick by tick from a script");
  cmd->add_option("hierarchy", options->hierarchy, "Manifest (.yaml) or PNML file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--script", options->script, "Tick script (see docs/cortex.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--period-ms", options->period_ms, "Time between ticks");
  cmd->add_option("--level", options->level,
                  "Level of a single net: team_organizer, behavior_coordinator or "
                  "behavior_executor");
  cmd->add_option("--max-firings", options->max_firings, "Livelock bound per net and tick");
  cmd->add_flag("--all-places", options->all_places, "Also print marked predicate places");
}

int RunRun(const RunOptions& options) {
  const cortex::Hierarchy hierarchy =
      cortex::HierarchyLoader::LoadManifest(ManifestFor(options), nullptr, nullptr);
  const cortex::TickScript script = cortex::ReadTickScript(options.script);

  // Every name the script uses must mean something in the hierarchy.
  const std::set<std::string> known(hierarchy.predicates().begin(), hierarchy.predicates().end());
  std::set<std::string> events;
  std::set<std::string> labels;
  for (int i = 0; i < hierarchy.num_nodes(); ++i) {
    const cortex::PetriNet& net = *hierarchy.node(i).net;
    for (const cortex::Transition& t : net.transitions()) {
      if (t.kind == cortex::TransitionKind::kEvent) events.insert(t.event_name);
    }
    for (const cortex::Place& p : net.places()) labels.insert(p.name);
  }
  std::vector<cortex::Diagnostic> errors;
  for (const cortex::ScriptTick& tick : script.ticks) {
    for (const auto& [name, value] : tick.predicates) {
      if (known.count(name) == 0) {
        errors.push_back(cortex::MakeError(script.file, tick.line,
                                           "no net reads predicate [" + name + "]",
                                           "a predicate of the hierarchy"));
      }
    }
    for (const std::string& e : tick.events) {
      if (events.count(e) == 0) {
        errors.push_back(cortex::MakeError(script.file, tick.line,
                                           "no net waits for event [" + e + "]",
                                           "the X of an event.X transition"));
      }
    }
    for (const auto* list : {&tick.expect_marked, &tick.expect_unmarked}) {
      for (const std::string& label : *list) {
        if (labels.count(label) == 0) {
          errors.push_back(cortex::MakeError(script.file, tick.line,
                                             "no net has a place labelled '" + label + "'",
                                             "a place label of the hierarchy"));
        }
      }
    }
  }
  if (!errors.empty()) throw cortex::LoadError(std::move(errors));

  std::map<std::string, bool> values;
  cortex::PredicateRegistry predicates;
  for (const std::string& name : hierarchy.predicates()) {
    values[name] = false;
    predicates.Register(name, [&values, name] { return values[name]; });
  }
  cortex::ActionRegistry actions;
  for (const std::string& name : hierarchy.actions()) {
    // Stand-ins for the real actions: they take the arguments the places give.
    cortex::ActionManifest manifest{name, "scripted stand-in", {}, {}};
    manifest.takes_any_arguments = true;
    actions.Register(std::move(manifest),
                     cortex::PlainActionFactory([] { return std::make_unique<ScriptedAction>(); }));
  }
  cortex::ExecutorOptions executor_options;
  executor_options.max_firings_per_tick = options.max_firings;
  cortex::HierarchyExecutor executor(hierarchy, predicates, actions, executor_options);
  TraceObserver trace(&std::cout);
  const cortex::Subscription subscription = executor.Subscribe(trace);

  int failures = 0;
  const auto period = std::chrono::duration<double, std::milli>(options.period_ms);
  for (const cortex::ScriptTick& line : script.ticks) {
    for (int r = 0; r < line.repeat; ++r) {
      const std::uint64_t number = executor.tick() + 1;
      const auto now =
          std::chrono::duration_cast<cortex::Duration>(period * static_cast<double>(number));
      std::cout << "tick " << number << " t=" << std::fixed << std::setprecision(3)
                << std::chrono::duration<double>(now).count() << "s  (" << script.file << ":"
                << line.line << ")\n";
      if (r == 0) {
        for (const auto& [name, value] : line.predicates) {
          if (values[name] != value)
            std::cout << "  set    " << name << "=" << (value ? 1 : 0) << "\n";
          values[name] = value;
        }
        for (const std::string& e : line.events) {
          std::cout << "  raise  event " << e << " (" << executor.RaiseEvent(e) << " net(s))\n";
        }
      }
      executor.Tick(now);
      for (int node : executor.RunningNodes()) {
        const cortex::PetriNet& net = *hierarchy.node(node).net;
        const cortex::Marking& m = executor.marking(node);
        std::string marked;
        for (int p = 0; p < net.num_places(); ++p) {
          const cortex::Place& place = net.place(cortex::PlaceId(p));
          const int k = m[cortex::PlaceId(p)];
          if (k == 0 || (!options.all_places && cortex::IsPredicatePlace(place.kind))) continue;
          marked += " " + place.name + (k > 1 ? "=" + std::to_string(k) : "");
        }
        std::cout << "  marked " << hierarchy.node(node).path << ":"
                  << (marked.empty() ? " -" : marked) << "\n";
      }
    }
    // Checks hold after the line's last tick.
    auto marked_somewhere = [&](const std::string& label) {
      for (int node : executor.RunningNodes()) {
        const cortex::PetriNet& net = *hierarchy.node(node).net;
        for (int p = 0; p < net.num_places(); ++p) {
          if (net.place(cortex::PlaceId(p)).name == label &&
              executor.marking(node)[cortex::PlaceId(p)] > 0) {
            return true;
          }
        }
      }
      return false;
    };
    for (const std::string& label : line.expect_marked) {
      if (!marked_somewhere(label)) {
        std::cerr << script.file << ":" << line.line << ": error: expected " << label
                  << " marked after tick " << executor.tick() << "\n";
        ++failures;
      }
    }
    for (const std::string& label : line.expect_unmarked) {
      if (marked_somewhere(label)) {
        std::cerr << script.file << ":" << line.line << ": error: expected " << label
                  << " not marked after tick " << executor.tick() << "\n";
        ++failures;
      }
    }
  }
  std::cout << "done: " << executor.tick() << " ticks, " << failures << " failed check(s)\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace petrel::pnet
