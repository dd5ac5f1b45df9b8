#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unordered_map>

#include "petrel/cortex/net_validator.h"
#include "petrel/cortex/pnml.h"
#include "pnml_internal.h"

namespace petrel::cortex {
namespace internal {

std::string_view LocalName(const tinyxml2::XMLElement* e) {
  const std::string_view name = e->Name();
  const std::size_t colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

const tinyxml2::XMLElement* Child(const tinyxml2::XMLElement* e, std::string_view name) {
  if (e == nullptr) return nullptr;
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c != nullptr;
       c = c->NextSiblingElement()) {
    if (LocalName(c) == name) return c;
  }
  return nullptr;
}

std::vector<const tinyxml2::XMLElement*> Children(const tinyxml2::XMLElement* e,
                                                  std::string_view name) {
  std::vector<const tinyxml2::XMLElement*> out;
  if (e == nullptr) return out;
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c != nullptr;
       c = c->NextSiblingElement()) {
    if (LocalName(c) == name) out.push_back(c);
  }
  return out;
}

std::string_view Trim(std::string_view s) {
  const char* ws = " \t\r\n";
  const std::size_t b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  const std::size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::string TrimmedText(const tinyxml2::XMLElement* e) {
  if (e == nullptr || e->GetText() == nullptr) return {};
  return std::string(Trim(e->GetText()));
}

std::string Attribute(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e == nullptr ? nullptr : e->Attribute(name);
  return v == nullptr ? std::string() : std::string(v);
}

std::optional<long long> ParseWholeNumber(std::string_view s) {
  s = Trim(s);
  if (s.empty()) return std::nullopt;
  long long v = 0;
  const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<double> ParseDecimal(std::string_view s) {
  s = Trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0;
  const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string FormatDecimal(double v) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

std::optional<Point> ReadPoint(const tinyxml2::XMLElement* e, Diagnostics* diagnostics) {
  if (e == nullptr) return std::nullopt;
  const std::optional<double> x = ParseDecimal(Attribute(e, "x"));
  const std::optional<double> y = ParseDecimal(Attribute(e, "y"));
  if (!x || !y) {
    diagnostics->Error(e->GetLineNum(),
                       "<" + std::string(LocalName(e)) + "> without numeric x and y",
                       "x=\"<number>\" y=\"<number>\"");
    return std::nullopt;
  }
  return Point{*x, *y};
}

std::optional<int> ParseTokenCount(std::string_view text, int minimum, const char* what, int line,
                                   Diagnostics* diagnostics) {
  const std::string shown(Trim(text));
  const std::string expected = minimum == 0 ? "an integer >= 0, written 3 or Default,3"
                                            : "an integer >= 1, written 3 or Default,3";
  std::string_view number = Trim(text);
  const std::size_t comma = number.find(',');
  if (comma != std::string_view::npos) {
    // PIPE2 token classes: "Default,3" (other classes must be empty).
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (;;) {
      const std::size_t c = number.find(',', start);
      parts.push_back(Trim(number.substr(start, c - start)));
      if (c == std::string_view::npos) break;
      start = c + 1;
    }
    if (parts.size() % 2 != 0) {
      diagnostics->Error(line, std::string(what) + " '" + shown + "' is malformed", expected);
      return std::nullopt;
    }
    for (std::size_t i = 2; i < parts.size(); i += 2) {
      const std::optional<long long> other = ParseWholeNumber(parts[i + 1]);
      if (!other || *other != 0) {
        diagnostics->Error(line, std::string(what) + " '" + shown + "' uses several token classes",
                           "a single token class");
        return std::nullopt;
      }
    }
    number = parts[1];
  }
  const std::optional<long long> v = ParseWholeNumber(number);
  if (!v) {
    if (const std::optional<double> d = ParseDecimal(number)) {
      diagnostics->Error(line, std::string(what) + " '" + shown + "' is not an integer", expected);
    } else {
      diagnostics->Error(line, std::string(what) + " '" + shown + "' is not a number", expected);
    }
    return std::nullopt;
  }
  if (*v < minimum) {
    diagnostics->Error(
        line,
        std::string(what) + " " + std::to_string(*v) + (*v < 0 ? " is negative" : " is too small"),
        expected);
    return std::nullopt;
  }
  if (*v > 1'000'000'000) {
    diagnostics->Error(line, std::string(what) + " " + std::to_string(*v) + " is too large",
                       "at most 1000000000");
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

std::optional<PetriNet> BuildNet(NetDraft draft, Diagnostics* diagnostics) {
  PetriNet net(draft.id);
  net.set_name(draft.name);
  net.set_type(draft.type);
  std::unordered_map<std::string, int> first_line;  // every id -> line of its first use
  auto claim = [&](const std::string& id, int line, const char* what) {
    if (id.empty()) {
      diagnostics->Error(line, std::string(what) + " without id", "an id attribute");
      return false;
    }
    const auto [it, fresh] = first_line.emplace(id, line);
    if (!fresh) {
      diagnostics->Error(
          line, "duplicate id '" + id + "' (first used at line " + std::to_string(it->second) + ")",
          "ids unique in the file");
    }
    return fresh;
  };
  for (Page& page : draft.pages) {
    if (claim(page.id, page.source_line, "page")) net.AddPage(std::move(page));
  }
  for (Place& place : draft.places) {
    if (claim(place.id, place.source_line, "place")) net.AddPlace(std::move(place));
  }
  // Rates may name any place, so they are parsed once all places are known.
  const RateExpression::PlaceResolver resolve = [&net](std::string_view name) {
    return net.FindPlace(name);
  };
  for (PendingTransition& pending : draft.transitions) {
    Transition& t = pending.transition;
    if (!pending.rate_text.empty()) {
      try {
        t.rate = RateExpression::Parse(pending.rate_text, resolve);
      } catch (const RateExpressionError& e) {
        diagnostics->Error(pending.rate_line, "transition '" + t.id + "': " + e.what());
      }
    }
    if (claim(t.id, t.source_line, "transition")) net.AddTransition(std::move(t));
  }
  std::unordered_map<std::string, std::string> reference;
  for (const NetDraft::Reference& r : draft.references) {
    if (claim(r.id, r.line, "reference node")) reference.emplace(r.id, r.ref);
  }
  auto resolve_node = [&](std::string id) {
    for (int hops = 0; hops < 64; ++hops) {
      const auto it = reference.find(id);
      if (it == reference.end()) break;
      id = it->second;
    }
    return id;
  };
  for (PendingArc& pending : draft.arcs) {
    Arc& arc = pending.arc;
    const int line = arc.source_line;
    if (!claim(arc.id, line, "arc")) continue;
    const std::string source = resolve_node(pending.source);
    const std::string target = resolve_node(pending.target);
    std::optional<PlaceId> sp;
    std::optional<PlaceId> tp;
    std::optional<TransitionId> st;
    std::optional<TransitionId> tt;
    bool ok = true;
    for (const auto& [end, id] : {std::pair<const char*, const std::string&>{"source", source},
                                  std::pair<const char*, const std::string&>{"target", target}}) {
      if (id.empty()) {
        diagnostics->Error(line, "arc '" + arc.id + "' has no " + end,
                           std::string("a ") + end + " attribute naming a place or transition");
        ok = false;
        continue;
      }
      const std::optional<PlaceId> p = net.FindPlace(id);
      const std::optional<TransitionId> t = net.FindTransition(id);
      const bool is_place = p && net.place(*p).id == id;
      const bool is_transition = t && net.transition(*t).id == id;
      if (!is_place && !is_transition) {
        diagnostics->Error(line, "arc '" + arc.id + "': " + end + " '" + id + "' does not exist",
                           "the id of a place or transition of this net");
        ok = false;
        continue;
      }
      if (std::string_view(end) == "source") {
        if (is_place)
          sp = p;
        else
          st = t;
      } else {
        if (is_place)
          tp = p;
        else
          tt = t;
      }
    }
    if (!ok) continue;
    if (sp && tt) {
      arc.place = *sp;
      arc.transition = *tt;
      arc.direction = ArcDirection::kPlaceToTransition;
    } else if (st && tp) {
      arc.place = *tp;
      arc.transition = *st;
      arc.direction = ArcDirection::kTransitionToPlace;
    } else {
      diagnostics->Error(line, "arc '" + arc.id + "' joins two " + (sp ? "places" : "transitions"),
                         "an arc between a place and a transition");
      continue;
    }
    if (arc.kind == ArcKind::kInhibitor && arc.direction != ArcDirection::kPlaceToTransition) {
      diagnostics->Error(line, "inhibitor arc '" + arc.id + "' points from a transition to a place",
                         "inhibitor arcs from a place to a transition");
      continue;
    }
    net.AddArc(std::move(arc));
  }
  if (diagnostics->has_errors()) return std::nullopt;
  return net;
}

namespace {

// ISO when the namespace says so or the net is split in pages; PIPE2 otherwise.
PnmlDialect DetectDialect(const tinyxml2::XMLElement* root) {
  const std::string ns = Attribute(root, "xmlns");
  if (ns.find("pnml.org") != std::string::npos) return PnmlDialect::kIso;
  for (const tinyxml2::XMLAttribute* a = root->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (std::string_view(a->Value()).find("pnml.org") != std::string_view::npos) {
      return PnmlDialect::kIso;
    }
  }
  const tinyxml2::XMLElement* net = Child(root, "net");
  if (net != nullptr && Child(net, "page") != nullptr) return PnmlDialect::kIso;
  return PnmlDialect::kPipe2;
}

std::string FileStem(const std::string& file) {
  std::string stem = file.substr(file.find_last_of('/') + 1);
  const std::size_t dot = stem.rfind('.');
  return dot == std::string::npos || dot == 0 ? stem : stem.substr(0, dot);
}

}  // namespace
}  // namespace internal

std::string_view PnmlDialectName(PnmlDialect dialect) {
  return dialect == PnmlDialect::kIso ? "iso" : "pipe2";
}

PnmlDocument ReadPnmlString(std::string_view text, const std::string& file_name,
                            const PnmlReadOptions& options) {
  internal::Diagnostics diagnostics(file_name);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    std::string what = doc.ErrorName();
    if (const char* detail = doc.ErrorStr()) what = detail;
    // tinyxml2 gives line 0 for an empty document: the problem is at its start.
    diagnostics.Error(std::max(1, doc.ErrorLineNum()), "malformed XML: " + what, "well-formed XML");
    throw LoadError(std::move(diagnostics.list()));
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || internal::LocalName(root) != "pnml") {
    diagnostics.Error(root == nullptr ? 1 : root->GetLineNum(),
                      std::string("root element is <") + (root ? root->Name() : "") + ">",
                      "<pnml>");
    throw LoadError(std::move(diagnostics.list()));
  }
  PnmlDocument out;
  out.dialect = internal::DetectDialect(root);
  internal::NetDraft draft;
  if (out.dialect == PnmlDialect::kIso) {
    internal::ReadIsoDraft(root, &draft, &diagnostics);
  } else {
    internal::ReadPipeDraft(root, &draft, &diagnostics);
  }
  if (draft.id.empty()) draft.id = internal::FileStem(file_name);
  std::optional<PetriNet> net;
  if (!diagnostics.has_errors()) net = internal::BuildNet(std::move(draft), &diagnostics);
  if (net && options.validate) {
    std::vector<Diagnostic> found = ValidateNet(*net, file_name);
    diagnostics.list().insert(diagnostics.list().end(), found.begin(), found.end());
  }
  if (diagnostics.has_errors()) {
    std::vector<Diagnostic> errors;
    for (Diagnostic& d : diagnostics.list()) {
      if (d.severity == Severity::kError) errors.push_back(std::move(d));
    }
    throw LoadError(std::move(errors));
  }
  out.net = std::move(*net);
  out.file = file_name;
  out.warnings = std::move(diagnostics.list());
  return out;
}

PnmlDocument ReadPnmlFile(const std::string& path, const PnmlReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError({MakeError(path, 0, "cannot open file", "a readable PNML file")});
  std::ostringstream text;
  text << in.rdbuf();
  return ReadPnmlString(text.str(), path, options);
}

}  // namespace petrel::cortex
