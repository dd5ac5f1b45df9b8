// Verifies the team's nets (cortex/nets/team, docs/nets.md) and the baseline
// opponent's (cortex/nets/baseline, docs/baseline.md): reachability with open
// predicates, no tick that can cycle, and the vocabulary against the real
// registries (wisdom's predicate table, atlas's actions and the team's).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "petrel/atlas/action_host.h"
#include "petrel/atlas/primitive_actions.h"
#include "petrel/cortex/hierarchy.h"
#include "petrel/cortex/hierarchy_manifest.h"
#include "petrel/cortex/pnml.h"
#include "petrel/cortex/reachability.h"
#include "petrel/robot/event_relay.h"
#include "petrel/robot/team_actions.h"
#include "petrel/robot/vocabulary.h"
#include "petrel/wisdom/clock.h"

namespace petrel {
namespace {

namespace fs = std::filesystem;
using cortex::ArcDirection;
using cortex::ArcKind;
using cortex::Marking;
using cortex::PetriNet;
using cortex::PlaceId;
using cortex::PlaceKind;
using cortex::TransitionId;
using cortex::TransitionKind;

const fs::path kNets = fs::path(PETREL_SOURCE_DIR) / "cortex" / "nets" / "team";
const fs::path kBaselineNets = fs::path(PETREL_SOURCE_DIR) / "cortex" / "nets" / "baseline";

// The exceptions to "no deadlock" (docs/nets.md, "Exceptions to the
// reachability checks"): net -> the place every deadlock marks, and why.
struct DeadlockException {
  const char* place;
  const char* reason;
};
const std::map<std::string, DeadlockException>& Exceptions() {
  static const std::map<std::string, DeadlockException> kTable = [] {
    std::map<std::string, DeadlockException> t;
    t["BehaviorStop"] = {"action.Stop", "single action: runs until the selecting net leaves"};
    t["BehaviorHalt"] = {"action.Stop(halt=true)",
                         "single action: runs until the selecting net leaves"};
    for (const char* send : {"BehaviorSendFoulFinished", "BehaviorSendStaticPassRequest",
                             "BehaviorSendStaticPassAccept", "BehaviorSendShortPassRequest",
                             "BehaviorSendLongPassRequest", "BehaviorSendDynamicPassAccept",
                             "BehaviorSendConfirm", "BehaviorSendCommitted", "BehaviorSendStopped",
                             "BehaviorAbandonCommitment", "BehaviorSendDoingPass"}) {
      t[send] = {"Sent", "one-shot: sending again would be a new protocol step"};
    }
    return t;
  }();
  return kTable;
}

std::vector<fs::path> NetFiles(const fs::path& dir = kNets) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".pnml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool IsMacro(const PetriNet& net) {
  return std::any_of(net.places().begin(), net.places().end(), [](const cortex::Place& p) {
    return p.kind == PlaceKind::kGoalReached || p.kind == PlaceKind::kGoalNotReached;
  });
}

bool IsPredicate(PlaceKind k) {
  return k == PlaceKind::kPredicate || k == PlaceKind::kNegatedPredicate;
}

// A finished macro is selected again by its parent: from each goal place a
// transition back to the initial marking (its non-predicate part).
PetriNet CloseMacro(const PetriNet& net) {
  PetriNet closed = net;
  for (int i = 0; i < net.num_places(); ++i) {
    const cortex::Place& goal = net.place(PlaceId(i));
    if (goal.kind != PlaceKind::kGoalReached && goal.kind != PlaceKind::kGoalNotReached) continue;
    const TransitionId restart = closed.AddTransition("Restart" + std::to_string(i));
    closed.AddArc(PlaceId(i), restart);
    for (int j = 0; j < net.num_places(); ++j) {
      const cortex::Place& p = net.place(PlaceId(j));
      if (p.initial_tokens > 0 && !IsPredicate(p.kind)) {
        closed.AddArc(restart, PlaceId(j), p.initial_tokens);
      }
    }
  }
  return closed;
}

TEST(TeamNetsTest, TheDirectoryHoldsEveryNet) {
  EXPECT_EQ(NetFiles().size(), 45u);
  for (const auto& [name, exception] : Exceptions()) {
    EXPECT_TRUE(fs::exists(kNets / (name + ".pnml"))) << name;
  }
}

// The team's nets and the baseline's.
std::vector<fs::path> AllNetFiles() {
  std::vector<fs::path> files = NetFiles();
  for (const fs::path& f : NetFiles(kBaselineNets)) files.push_back(f);
  return files;
}

TEST(TeamNetsTest, TheBaselineDirectoryHoldsItsSixNets) {
  EXPECT_EQ(NetFiles(kBaselineNets).size(), 6u);
}

TEST(TeamNetsTest, EveryNetIsSafeDeadlockFreeAndMarksEveryPlaceWithOpenPredicates) {
  for (const fs::path& file : AllNetFiles()) {
    const cortex::PnmlDocument doc = cortex::ReadPnmlFile(file.string());
    const std::string name = file.stem().string();
    EXPECT_TRUE(doc.warnings.empty()) << name << ": " << doc.warnings.front().message;
    const PetriNet net = IsMacro(doc.net) ? CloseMacro(doc.net) : doc.net;
    cortex::ReachabilityOptions options;
    options.open_predicates = true;
    options.check_liveness = false;
    options.max_deadlock_examples = 1000;
    const cortex::ReachabilityResult r = cortex::ExploreReachability(net, options);
    SCOPED_TRACE(name);
    EXPECT_TRUE(r.complete);
    EXPECT_TRUE(r.safe);
    EXPECT_TRUE(r.dead_transitions.empty()) << net.transition(r.dead_transitions.front()).name;
    EXPECT_TRUE(r.never_marked_places.empty()) << net.place(r.never_marked_places.front()).name;
    const auto exception = Exceptions().find(name);
    if (exception == Exceptions().end()) {
      EXPECT_EQ(r.deadlocks, 0u);
      continue;
    }
    // Every deadlock is the documented resting place.
    EXPECT_GT(r.deadlocks, 0u);
    EXPECT_EQ(r.deadlock_examples.size(), r.deadlocks);
    const PlaceId rest = net.GetPlace(exception->second.place);
    for (const Marking& m : r.deadlock_examples) EXPECT_EQ(m[rest], 1) << FormatMarking(net, m);
  }
}

// No tick can cycle: for every marking reachable with open predicates and
// every valuation of the net's predicates, the immediate transitions enabled
// under that valuation form no cycle. (Events are consumed when taken and a
// macro's outcome is forgotten when its place is emptied, so event and
// GOAL_* transitions cannot repeat within a tick.)
class TickCycleChecker {
 public:
  explicit TickCycleChecker(const PetriNet& net) : net_(net) {
    for (int i = 0; i < net.num_places(); ++i) {
      const cortex::Place& p = net.place(PlaceId(i));
      if (IsPredicate(p.kind)) {
        const auto [it, added] = pair_.emplace(p.base_name, static_cast<int>(pair_.size()));
        predicate_of_[i] = {it->second, p.kind == PlaceKind::kPredicate};
      } else {
        state_index_[i] = static_cast<int>(state_places_.size());
        state_places_.push_back(i);
      }
    }
    for (int t = 0; t < net.num_transitions(); ++t) guards_.push_back(Guard(TransitionId(t)));
  }

  /// An empty string, or a description of a cycle found.
  std::string Check() {
    Explore();
    const int k = static_cast<int>(pair_.size());
    for (std::uint32_t v = 0; v < (1u << k); ++v) {
      const std::string cycle = FindCycle(v);
      if (!cycle.empty()) return cycle;
    }
    return {};
  }

  std::size_t num_states() const { return states_.size(); }

 private:
  struct TransitionGuard {
    std::uint32_t must_be_true = 0;
    std::uint32_t must_be_false = 0;
    bool contradictory = false;
  };

  TransitionGuard Guard(TransitionId t) const {
    TransitionGuard g;
    for (cortex::ArcId a : net_.arcs_of(t)) {
      const cortex::Arc& arc = net_.arc(a);
      if (arc.direction != ArcDirection::kPlaceToTransition) continue;
      const auto it = predicate_of_.find(arc.place.value());
      if (it == predicate_of_.end()) continue;
      const std::uint32_t bit = 1u << it->second.first;
      (it->second.second ? g.must_be_true : g.must_be_false) |= bit;
    }
    g.contradictory = (g.must_be_true & g.must_be_false) != 0;
    return g;
  }

  // The successor of @p state by @p t, or false if t is not enabled there
  // (predicates aside).
  bool Fire(const std::vector<int>& state, TransitionId t, std::vector<int>* next) const {
    *next = state;
    for (cortex::ArcId a : net_.arcs_of(t)) {
      const cortex::Arc& arc = net_.arc(a);
      const auto s = state_index_.find(arc.place.value());
      if (s == state_index_.end()) continue;  // a predicate: read, given back
      if (arc.kind == ArcKind::kInhibitor) {
        if (state[static_cast<std::size_t>(s->second)] >= arc.weight) return false;
      } else if (arc.direction == ArcDirection::kPlaceToTransition) {
        if (state[static_cast<std::size_t>(s->second)] < arc.weight) return false;
      }
    }
    for (cortex::ArcId a : net_.arcs_of(t)) {
      const cortex::Arc& arc = net_.arc(a);
      const auto s = state_index_.find(arc.place.value());
      if (s == state_index_.end() || arc.kind == ArcKind::kInhibitor) continue;
      (*next)[static_cast<std::size_t>(s->second)] +=
          arc.direction == ArcDirection::kPlaceToTransition ? -arc.weight : arc.weight;
    }
    return true;
  }

  void Explore() {
    std::vector<int> initial;
    for (int p : state_places_) initial.push_back(net_.place(PlaceId(p)).initial_tokens);
    index_[initial] = 0;
    states_.push_back(initial);
    successors_.emplace_back();
    for (std::size_t i = 0; i < states_.size(); ++i) {
      for (int t = 0; t < net_.num_transitions(); ++t) {
        if (guards_[static_cast<std::size_t>(t)].contradictory) continue;
        std::vector<int> next;
        if (!Fire(states_[i], TransitionId(t), &next)) continue;
        auto [it, added] = index_.emplace(next, static_cast<int>(states_.size()));
        if (added) {
          states_.push_back(next);
          successors_.emplace_back();
        }
        successors_[i].push_back({t, it->second});
      }
    }
  }

  std::string FindCycle(std::uint32_t valuation) const {
    // Colours: 0 unvisited, 1 on the stack, 2 done.
    std::vector<int> colour(states_.size(), 0);
    for (std::size_t root = 0; root < states_.size(); ++root) {
      if (colour[root] != 0) continue;
      std::vector<std::pair<int, std::size_t>> stack = {{static_cast<int>(root), 0}};
      colour[root] = 1;
      while (!stack.empty()) {
        auto& [state, next_edge] = stack.back();
        const auto& edges = successors_[static_cast<std::size_t>(state)];
        if (next_edge == edges.size()) {
          colour[static_cast<std::size_t>(state)] = 2;
          stack.pop_back();
          continue;
        }
        const auto [t, target] = edges[next_edge++];
        const cortex::Transition& tr = net_.transition(TransitionId(t));
        const TransitionGuard& g = guards_[static_cast<std::size_t>(t)];
        if (tr.kind != TransitionKind::kImmediate || (g.must_be_true & ~valuation) != 0 ||
            (g.must_be_false & valuation) != 0) {
          continue;
        }
        if (colour[static_cast<std::size_t>(target)] == 1) {
          return "cycle through " + tr.name + " under valuation " + Describe(valuation);
        }
        if (colour[static_cast<std::size_t>(target)] == 0) {
          colour[static_cast<std::size_t>(target)] = 1;
          stack.push_back({target, 0});
        }
      }
    }
    return {};
  }

  std::string Describe(std::uint32_t valuation) const {
    std::string out;
    for (const auto& [name, bit] : pair_) {
      out += name + ((valuation >> bit) & 1u ? "=1 " : "=0 ");
    }
    return out;
  }

  struct VectorHash {
    std::size_t operator()(const std::vector<int>& v) const {
      std::size_t h = 0;
      for (int x : v) h = h * 31 + static_cast<std::size_t>(x);
      return h;
    }
  };

  const PetriNet& net_;
  std::map<std::string, int> pair_;                   // predicate name -> bit
  std::map<int, std::pair<int, bool>> predicate_of_;  // place -> (bit, positive)
  std::map<int, int> state_index_;                    // non-predicate place -> index
  std::vector<int> state_places_;
  std::vector<TransitionGuard> guards_;
  std::unordered_map<std::vector<int>, int, VectorHash> index_;
  std::vector<std::vector<int>> states_;
  std::vector<std::vector<std::pair<int, int>>> successors_;  // (transition, state)
};

TEST(TeamNetsTest, NoTickCanCycleWhateverThePredicatesSay) {
  for (const fs::path& file : AllNetFiles()) {
    const cortex::PnmlDocument doc = cortex::ReadPnmlFile(file.string());
    TickCycleChecker dut(doc.net);
    EXPECT_EQ(dut.Check(), "") << file.stem().string();
    EXPECT_GT(dut.num_states(), 0u);
  }
}

TEST(TeamNetsTest, TheCheckerFindsACycle) {
  // T1 and T2 both read SeeBall: under SeeBall=1 a tick would never end.
  PetriNet net("Cycle");
  const PlaceId a = net.AddPlace("action.A", 1), b = net.AddPlace("action.B");
  const PlaceId see = net.AddPlace("predicate.SeeBall"),
                not_see = net.AddPlace("predicate.NOT_SeeBall", 1);
  (void)not_see;
  const TransitionId t1 = net.AddTransition("T1"), t2 = net.AddTransition("T2");
  net.AddArc(a, t1);
  net.AddArc(t1, b);
  net.AddArc(b, t2);
  net.AddArc(t2, a);
  for (TransitionId t : {t1, t2}) {
    net.AddArc(see, t);
    net.AddArc(t, see);
  }
  TickCycleChecker dut(net);
  EXPECT_NE(dut.Check().find("SeeBall=1"), std::string::npos);
}

// The real registries, as a Robot has them (robot/vocabulary.h): every wisdom
// predicate, the team's actions and atlas's primitive actions.
struct RealRegistries {
  RealRegistries() : world(wisdom::WorldModelConfig{}, &clock) {
    robot::RegisterVocabulary(robot::VocabularyBindings{&world, &memory, &host, &relay, nullptr},
                              &vocabulary);
  }
  wisdom::ManualClock clock;
  wisdom::WorldModel world;
  wisdom::PredicateMemory memory;
  atlas::ActionHost host;
  robot::EventRelay relay;
  robot::Vocabulary vocabulary;
};

TEST(TeamNetsTest, BothManifestsLoadWithTheRealRegistriesAndNoWarning) {
  RealRegistries registries;
  for (const fs::path& manifest : {kNets / "robot.yaml", kNets / "keeper.yaml",
                                   kBaselineNets / "robot.yaml", kBaselineNets / "keeper.yaml"}) {
    SCOPED_TRACE(manifest.string());
    const cortex::Hierarchy h = cortex::HierarchyLoader::LoadManifest(
        cortex::ReadHierarchyManifest(manifest.string()), &registries.vocabulary.predicates,
        &registries.vocabulary.actions);
    EXPECT_TRUE(h.warnings().empty()) << h.warnings().front().message;
    // Every action is atlas's or the team's, never both.
    const std::vector<std::string>& atlas_names = atlas::PrimitiveActionNames();
    const std::vector<std::string>& team_names = robot::TeamActionNames();
    for (const std::string& a : h.actions()) {
      const bool is_atlas =
          std::find(atlas_names.begin(), atlas_names.end(), a) != atlas_names.end();
      const bool is_team = std::find(team_names.begin(), team_names.end(), a) != team_names.end();
      EXPECT_NE(is_atlas, is_team) << a;
    }
  }
}

// The baseline plays without the team's commitments: its field player uses
// none of the team's actions but SendStopped (its tactics stop a robot as the
// team's do).
TEST(TeamNetsTest, TheBaselineFieldPlayerMakesNoCommitment) {
  const cortex::Hierarchy h = cortex::HierarchyLoader::LoadManifest(
      cortex::ReadHierarchyManifest((kBaselineNets / "robot.yaml").string()), nullptr, nullptr);
  for (const std::string& team : robot::TeamActionNames()) {
    const bool used = std::find(h.actions().begin(), h.actions().end(), team) != h.actions().end();
    EXPECT_EQ(used, team == "SendStopped") << team;
  }
  for (const char* a : {"CatchBall", "Dribble2Goal", "TurnAroundBallToOppGoal", "Kick"}) {
    EXPECT_NE(std::find(h.actions().begin(), h.actions().end(), a), h.actions().end()) << a;
  }
}

TEST(TeamNetsTest, TheFieldPlayerUsesEveryTeamAction) {
  const cortex::Hierarchy h = cortex::HierarchyLoader::LoadManifest(
      cortex::ReadHierarchyManifest((kNets / "robot.yaml").string()), nullptr, nullptr);
  for (const std::string& team : robot::TeamActionNames()) {
    EXPECT_NE(std::find(h.actions().begin(), h.actions().end(), team), h.actions().end()) << team;
  }
}

}  // namespace
}  // namespace petrel
