#include "test_nets.h"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "petrel/cortex/pnml.h"

namespace petrel::cortex::testing_nets {
namespace {

std::string Trim(std::string s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const std::size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) {
    part = Trim(part);
    if (!part.empty()) out.push_back(part);
  }
  return out;
}

PlaceId PlaceOf(PetriNet* net, const std::string& name) {
  if (const auto p = net->FindPlace(name)) return *p;
  return net->AddPlace(name);
}

}  // namespace

PetriNet BuildNet(std::string_view spec, const std::string& id) {
  PetriNet net(id);
  std::istringstream in{std::string(spec)};
  std::string line;
  std::vector<std::pair<std::string, int>> marking;
  while (std::getline(in, line)) {
    line = Trim(line);
    if (line.empty()) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) throw std::invalid_argument("no ':' in '" + line + "'");
    std::string head = Trim(line.substr(0, colon));
    const std::string body = Trim(line.substr(colon + 1));
    if (head == "marking") {
      std::istringstream tokens(body);
      std::string token;
      while (tokens >> token) {
        // `action.Kick(strength=1)=2`: the count's '=' comes after the arguments.
        const std::size_t close = token.rfind(')');
        const std::size_t eq = token.find('=', close == std::string::npos ? 0 : close);
        const std::string name = token.substr(0, eq);
        const int k = eq == std::string::npos ? 1 : std::stoi(token.substr(eq + 1));
        marking.emplace_back(name, k);
        PlaceOf(&net, name);
      }
      continue;
    }
    Transition t;
    const std::size_t bracket = head.find('[');
    if (bracket != std::string::npos) {
      const std::string attrs = head.substr(bracket + 1, head.find(']') - bracket - 1);
      for (const std::string& attr : Split(attrs, ',')) {
        const std::size_t eq = attr.find('=');
        const std::string key = Trim(attr.substr(0, eq));
        const std::string value = Trim(attr.substr(eq + 1));
        if (key == "priority") {
          t.priority = std::stoi(value);
        } else if (key == "weight") {
          t.weight = std::stod(value);
        } else {
          throw std::invalid_argument("unknown attribute '" + key + "'");
        }
      }
      head = Trim(head.substr(0, bracket));
    }
    t.name = head;
    const std::size_t arrow = body.find("->");
    if (arrow == std::string::npos) throw std::invalid_argument("no '->' in '" + line + "'");
    const std::vector<std::string> inputs = Split(body.substr(0, arrow), '+');
    const std::vector<std::string> outputs = Split(body.substr(arrow + 2), '+');
    // Places first (so ids follow first mention), then the transition.
    struct ArcSpec {
      std::string place;
      int weight;
      bool inhibitor;
      bool input;
    };
    std::vector<ArcSpec> arcs;
    for (int pass = 0; pass < 2; ++pass) {
      for (std::string term : pass == 0 ? inputs : outputs) {
        ArcSpec a{"", 1, false, pass == 0};
        if (term[0] == '!') {
          a.inhibitor = true;
          term = term.substr(1);
        }
        const std::size_t star = term.find('*');
        if (star != std::string::npos) {
          a.weight = std::stoi(term.substr(0, star));
          term = term.substr(star + 1);
        }
        a.place = Trim(term);
        PlaceOf(&net, a.place);
        arcs.push_back(a);
      }
    }
    const TransitionId tid = net.AddTransition(std::move(t));
    for (const ArcSpec& a : arcs) {
      const PlaceId p = *net.FindPlace(a.place);
      if (a.inhibitor) {
        net.AddInhibitorArc(p, tid, a.weight);
      } else if (a.input) {
        net.AddArc(p, tid, a.weight);
      } else {
        net.AddArc(tid, p, a.weight);
      }
    }
  }
  if (marking.empty()) return net;
  // Rebuild with the initial marking (places are immutable once added).
  PetriNet marked(id);
  for (const Place& p : net.places()) {
    Place copy = p;
    for (const auto& [name, k] : marking) {
      if (name == p.name) copy.initial_tokens = k;
    }
    marked.AddPlace(copy);
  }
  for (const Transition& t : net.transitions()) marked.AddTransition(t);
  for (const Arc& a : net.arcs()) marked.AddArc(a);
  return marked;
}

void AddNet(InMemoryNetLibrary* library, const std::string& name, std::string_view spec) {
  library->Add(name, WritePnml(BuildNet(spec, name), PnmlDialect::kIso));
}

}  // namespace petrel::cortex::testing_nets
