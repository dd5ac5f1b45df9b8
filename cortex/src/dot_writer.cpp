#include "petrel/cortex/dot_writer.h"

#include <set>
#include <sstream>
#include <stdexcept>

namespace petrel::cortex {
namespace {

std::string Quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct Style {
  const char* fill;
  const char* legend;
};

Style PlaceStyle(PlaceKind kind) {
  switch (kind) {
    case PlaceKind::kAction: return {"#cfe2ff", "action place"};
    case PlaceKind::kRole: return {"#e2d9f3", "role place"};
    case PlaceKind::kBehavior: return {"#cff4fc", "behavior place"};
    case PlaceKind::kPredicate: return {"#d1e7dd", "predicate place"};
    case PlaceKind::kNegatedPredicate: return {"#f8d7da", "predicate.NOT_ place"};
    case PlaceKind::kMacro: return {"#fff3cd", "macro place"};
    case PlaceKind::kGoalReached: return {"#a3cfbb", "GOAL_REACHED place"};
    case PlaceKind::kGoalNotReached: return {"#f1aeb5", "GOAL_NOT_REACHED place"};
    case PlaceKind::kMemory: return {"#ffffff", "memory place"};
  }
  return {"#ffffff", ""};
}

Style TransitionStyle(const Transition& t) {
  if (t.timed) return {"#ffffff", "timed transition"};
  switch (t.kind) {
    case TransitionKind::kEvent: return {"#fd7e14", "event transition"};
    case TransitionKind::kGoalReached: return {"#198754", "GOAL_REACHED transition"};
    case TransitionKind::kGoalNotReached: return {"#dc3545", "GOAL_NOT_REACHED transition"};
    case TransitionKind::kImmediate: return {"#000000", "immediate transition"};
  }
  return {"#000000", ""};
}

std::string Tokens(int k) {
  if (k == 0) return "";
  if (k == 1) return "\xE2\x97\x8F";  // a black circle
  return std::to_string(k);
}

}  // namespace

std::string WriteDot(const PetriNet& net, const DotOptions& options) {
  const Marking marking = options.marking != nullptr ? *options.marking : net.initial_marking();
  std::ostringstream out;
  out << "digraph " << Quote(net.name()) << " {\n"
      << "  rankdir=LR;\n"
      << "  node [fontname=\"Helvetica\", fontsize=10];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  std::set<std::string> place_kinds;
  std::set<std::string> transition_kinds;
  for (int i = 0; i < net.num_places(); ++i) {
    const Place& p = net.place(PlaceId(i));
    const Style style = PlaceStyle(p.kind);
    place_kinds.insert(std::string(style.fill) + "\n" + style.legend);
    out << "  p" << i << " [shape=" << (p.kind == PlaceKind::kMacro ? "doublecircle" : "circle")
        << ", width=0.4, fixedsize=true, style=filled, fillcolor=\"" << style.fill
        << "\", label=" << Quote(Tokens(marking[PlaceId(i)])) << ", xlabel=" << Quote(p.name)
        << "];\n";
  }
  for (int i = 0; i < net.num_transitions(); ++i) {
    const Transition& t = net.transition(TransitionId(i));
    const Style style = TransitionStyle(t);
    transition_kinds.insert(std::string(style.fill) + "\n" + style.legend);
    std::string label = t.name;
    if (t.priority != 1) label += " [prio " + std::to_string(t.priority) + "]";
    if (t.timed) label += " [rate " + t.rate.text() + "]";
    out << "  t" << i << " [shape=box, style=filled, fillcolor=\"" << style.fill << "\", "
        << (t.timed ? "width=0.3, height=0.4" : "width=0.08, height=0.4")
        << ", fixedsize=true, label=\"\", xlabel=" << Quote(label) << "];\n";
  }
  for (const Arc& a : net.arcs()) {
    const std::string p = "p" + std::to_string(a.place.value());
    const std::string t = "t" + std::to_string(a.transition.value());
    const bool in = a.direction == ArcDirection::kPlaceToTransition;
    out << "  " << (in ? p : t) << " -> " << (in ? t : p);
    std::string attrs;
    if (a.weight != 1) attrs += "label=\"" + std::to_string(a.weight) + "\"";
    if (a.kind == ArcKind::kInhibitor)
      attrs += std::string(attrs.empty() ? "" : ", ") + "arrowhead=odot";
    if (!attrs.empty()) out << " [" << attrs << "]";
    out << ";\n";
  }
  if (options.legend) {
    out << "  subgraph cluster_legend {\n    label=\"legend\"; fontsize=9; color=gray;\n";
    int n = 0;
    for (const std::string& k : place_kinds) {
      const std::size_t nl = k.find('\n');
      out << "    legend" << n++ << " [shape=circle, width=0.25, fixedsize=true, style=filled, "
          << "fillcolor=\"" << k.substr(0, nl)
          << "\", label=\"\", xlabel=" << Quote(k.substr(nl + 1)) << "];\n";
    }
    for (const std::string& k : transition_kinds) {
      const std::size_t nl = k.find('\n');
      out << "    legend" << n++ << " [shape=box, width=0.08, height=0.3, fixedsize=true, "
          << "style=filled, fillcolor=\"" << k.substr(0, nl)
          << "\", label=\"\", xlabel=" << Quote(k.substr(nl + 1)) << "];\n";
    }
    out << "  }\n";
  }
  out << "}\n";
  return out.str();
}

Marking ParseMarking(const PetriNet& net, std::string_view text) {
  Marking marking(net.num_places());
  std::string cleaned;
  bool comment = false;
  for (char c : text) {
    if (c == '#') comment = true;
    if (c == '\n') comment = false;
    if (comment) continue;
    cleaned += (c == ',' || c == '\n' || c == '\t' || c == '\r') ? ' ' : c;
  }
  std::istringstream in(cleaned);
  std::string entry;
  while (in >> entry) {
    const std::size_t eq = entry.rfind('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("marking entry '" + entry + "' (expected place=k)");
    }
    const std::string name = entry.substr(0, eq);
    const std::optional<PlaceId> p = net.FindPlace(name);
    if (!p) throw std::invalid_argument("marking names unknown place '" + name + "'");
    const std::string count = entry.substr(eq + 1);
    std::size_t used = 0;
    int k = -1;
    try {
      k = std::stoi(count, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != count.size() || count.empty() || k < 0) {
      throw std::invalid_argument("marking entry '" + entry +
                                  "' has a bad count (expected an integer >= 0)");
    }
    marking[*p] = k;
  }
  return marking;
}

}  // namespace petrel::cortex
