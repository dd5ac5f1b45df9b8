// PIPE2's dialect: no namespace and no pages, values in <value> elements,
// markings and weights written "3" or "Default,3", GSPN attributes per
// transition, arc shapes as <arcpath> lists and <type value="inhibitor"/>.

#include "pnml_internal.h"

namespace petrel::cortex::internal {
namespace {

using tinyxml2::XMLElement;

// <x><value>..</value></x>, or nullopt when <x> is absent.
std::optional<std::pair<std::string, int>> Value(const XMLElement* owner, std::string_view name) {
  const XMLElement* e = Child(owner, name);
  if (e == nullptr) return std::nullopt;
  const XMLElement* v = Child(e, "value");
  return std::make_pair(TrimmedText(v != nullptr ? v : e),
                        v != nullptr ? v->GetLineNum() : e->GetLineNum());
}

void ReadName(const XMLElement* owner, std::string* name, std::optional<Point>* offset,
              Diagnostics* diagnostics) {
  const XMLElement* n = Child(owner, "name");
  if (n == nullptr) return;
  const XMLElement* v = Child(n, "value");
  *name = TrimmedText(v != nullptr ? v : Child(n, "text"));
  *offset = ReadPoint(Child(Child(n, "graphics"), "offset"), diagnostics);
}

std::optional<bool> ReadBool(const XMLElement* owner, std::string_view name, bool fallback,
                             Diagnostics* diagnostics) {
  const auto v = Value(owner, name);
  if (!v) return fallback;
  if (v->first == "true") return true;
  if (v->first == "false") return false;
  diagnostics->Error(v->second,
                     "<" + std::string(name) + "> value '" + v->first + "' is not a boolean",
                     "true or false");
  return std::nullopt;
}

void ReadPlace(const XMLElement* e, NetDraft* draft, Diagnostics* diagnostics) {
  Place p;
  p.id = Attribute(e, "id");
  p.source_line = e->GetLineNum();
  ReadName(e, &p.name, &p.name_offset, diagnostics);
  p.position = ReadPoint(Child(Child(e, "graphics"), "position"), diagnostics);
  if (const auto m = Value(e, "initialMarking")) {
    if (const auto k = ParseTokenCount(m->first, 0, "initial marking", m->second, diagnostics)) {
      p.initial_tokens = *k;
    }
  }
  if (const auto c = Value(e, "capacity")) {
    if (const auto k = ParseTokenCount(c->first, 0, "capacity", c->second, diagnostics)) {
      p.capacity = *k;
    }
  }
  draft->places.push_back(std::move(p));
}

void ReadTransition(const XMLElement* e, NetDraft* draft, Diagnostics* diagnostics) {
  PendingTransition pending;
  Transition& t = pending.transition;
  t.id = Attribute(e, "id");
  t.source_line = e->GetLineNum();
  ReadName(e, &t.name, &t.name_offset, diagnostics);
  t.position = ReadPoint(Child(Child(e, "graphics"), "position"), diagnostics);
  if (const auto o = Value(e, "orientation")) {
    const auto v = ParseDecimal(o->first);
    if (!v)
      diagnostics->Error(o->second, "orientation '" + o->first + "' is not a number",
                         "an angle in degrees");
    t.orientation = static_cast<int>(v.value_or(0));
  }
  t.timed = ReadBool(e, "timed", false, diagnostics).value_or(false);
  t.infinite_server = ReadBool(e, "infiniteServer", false, diagnostics).value_or(false);
  if (const auto p = Value(e, "priority")) {
    const auto v = ParseWholeNumber(p->first);
    if (!v)
      diagnostics->Error(p->second, "priority '" + p->first + "' is not an integer",
                         "an integer >= 0");
    t.priority = static_cast<int>(v.value_or(1));
  }
  if (const auto r = Value(e, "rate")) {
    pending.rate_text = r->first;
    pending.rate_line = r->second;
    if (r->first.empty()) {
      diagnostics->Error(r->second, "empty <rate>", "a number or a rate expression");
    }
    // PIPE2 keeps an immediate transition's weight in its rate field.
    if (!t.timed) {
      if (const auto w = ParseDecimal(r->first)) t.weight = *w;
    }
  }
  if (const auto w = Value(e, "weight")) {
    const auto v = ParseDecimal(w->first);
    if (!v || *v <= 0) {
      diagnostics->Error(w->second, "weight '" + w->first + "' is not positive", "a number > 0");
    }
    t.weight = v.value_or(1.0);
  }
  draft->transitions.push_back(std::move(pending));
}

void ReadArc(const XMLElement* e, NetDraft* draft, Diagnostics* diagnostics) {
  PendingArc pending;
  Arc& a = pending.arc;
  a.id = Attribute(e, "id");
  a.source_line = e->GetLineNum();
  pending.source = Attribute(e, "source");
  pending.target = Attribute(e, "target");
  if (const auto w = Value(e, "inscription")) {
    if (const auto k = ParseTokenCount(w->first, 1, "arc weight", w->second, diagnostics)) {
      a.weight = *k;
    }
  }
  if (const XMLElement* type = Child(e, "type")) {
    const std::string value = Attribute(type, "value");
    if (value == "inhibitor") {
      a.kind = ArcKind::kInhibitor;
    } else if (value != "normal" && !value.empty()) {
      diagnostics->Error(type->GetLineNum(), "unsupported arc type '" + value + "'",
                         "normal or inhibitor");
    }
  }
  std::vector<ArcPoint> path;
  for (const XMLElement* p : Children(e, "arcpath")) {
    if (const auto point = ReadPoint(p, diagnostics)) {
      path.push_back(ArcPoint{*point, Attribute(p, "curvePoint") == "true"});
    }
  }
  // PIPE2's path starts and ends on the two nodes; only the middle is shape.
  if (path.size() >= 2) {
    a.end_points = std::make_pair(path.front().point, path.back().point);
    a.waypoints.assign(path.begin() + 1, path.end() - 1);
  }
  draft->arcs.push_back(std::move(pending));
}

}  // namespace

void ReadPipeDraft(const XMLElement* root, NetDraft* draft, Diagnostics* diagnostics) {
  const std::vector<const XMLElement*> nets = Children(root, "net");
  if (nets.empty()) {
    diagnostics->Error(root->GetLineNum(), "no <net> in <pnml>", "one <net id=... type=...>");
    return;
  }
  if (nets.size() > 1) {
    diagnostics->Error(nets[1]->GetLineNum(), "several <net> elements in one file",
                       "one net per file");
    return;
  }
  const XMLElement* net = nets.front();
  draft->id = Attribute(net, "id");
  draft->type = Attribute(net, "type");
  int enabled_classes = 0;
  for (const XMLElement* c = net->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    const std::string_view n = LocalName(c);
    if (n == "place") {
      ReadPlace(c, draft, diagnostics);
    } else if (n == "transition") {
      ReadTransition(c, draft, diagnostics);
    } else if (n == "arc") {
      ReadArc(c, draft, diagnostics);
    } else if (n == "token") {
      if (Attribute(c, "enabled") != "false" && ++enabled_classes > 1) {
        diagnostics->Error(c->GetLineNum(),
                           "token class '" + Attribute(c, "id") + "' is a second token class",
                           "a single token class (coloured nets are not supported)");
      }
    }
    // labels, stateGroup and other editor data are not needed.
  }
}

}  // namespace petrel::cortex::internal
