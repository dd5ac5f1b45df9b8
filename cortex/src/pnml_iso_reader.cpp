// ISO/IEC 15909-2 place/transition nets, as the Model Checking Contest writes
// them, plus petrel's toolspecific block for GSPN attributes and inhibitors.

#include "pnml_internal.h"

namespace petrel::cortex::internal {
namespace {

using tinyxml2::XMLElement;

// <name><text>..</text><graphics><offset/></graphics></name>
void ReadName(const XMLElement* owner, std::string* name, std::optional<Point>* offset,
              Diagnostics* diagnostics) {
  const XMLElement* n = Child(owner, "name");
  if (n == nullptr) return;
  *name = TrimmedText(Child(n, "text"));
  if (offset != nullptr) *offset = ReadPoint(Child(Child(n, "graphics"), "offset"), diagnostics);
}

const XMLElement* PetrelToolData(const XMLElement* owner) {
  for (const XMLElement* t : Children(owner, "toolspecific")) {
    if (Attribute(t, "tool") == kPetrelTool) return t;
  }
  return nullptr;
}

std::optional<bool> ParseBool(const std::string& s) {
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  return std::nullopt;
}

void ReadPlace(const XMLElement* e, const std::string& page, NetDraft* draft,
               Diagnostics* diagnostics) {
  Place p;
  p.id = Attribute(e, "id");
  p.source_line = e->GetLineNum();
  p.page_id = page;
  ReadName(e, &p.name, &p.name_offset, diagnostics);
  p.position = ReadPoint(Child(Child(e, "graphics"), "position"), diagnostics);
  if (const XMLElement* m = Child(e, "initialMarking")) {
    const XMLElement* text = Child(m, "text");
    const int line = text != nullptr ? text->GetLineNum() : m->GetLineNum();
    if (const auto k =
            ParseTokenCount(TrimmedText(text), 0, "initial marking", line, diagnostics)) {
      p.initial_tokens = *k;
    }
  }
  if (const XMLElement* tool = PetrelToolData(e)) {
    if (const XMLElement* c = Child(tool, "capacity")) {
      if (const auto k =
              ParseTokenCount(TrimmedText(c), 0, "capacity", c->GetLineNum(), diagnostics)) {
        p.capacity = *k;
      }
    }
  }
  draft->places.push_back(std::move(p));
}

void ReadTransition(const XMLElement* e, const std::string& page, NetDraft* draft,
                    Diagnostics* diagnostics) {
  PendingTransition pending;
  Transition& t = pending.transition;
  t.id = Attribute(e, "id");
  t.source_line = e->GetLineNum();
  t.page_id = page;
  ReadName(e, &t.name, &t.name_offset, diagnostics);
  t.position = ReadPoint(Child(Child(e, "graphics"), "position"), diagnostics);
  if (const XMLElement* tool = PetrelToolData(e)) {
    if (const XMLElement* c = Child(tool, "timed")) {
      const auto b = ParseBool(TrimmedText(c));
      if (!b) diagnostics->Error(c->GetLineNum(), "<timed> is not a boolean", "true or false");
      t.timed = b.value_or(false);
    }
    if (const XMLElement* c = Child(tool, "infiniteServer")) {
      const auto b = ParseBool(TrimmedText(c));
      if (!b) {
        diagnostics->Error(c->GetLineNum(), "<infiniteServer> is not a boolean", "true or false");
      }
      t.infinite_server = b.value_or(false);
    }
    if (const XMLElement* c = Child(tool, "rate")) {
      pending.rate_text = TrimmedText(c);
      pending.rate_line = c->GetLineNum();
      if (pending.rate_text.empty()) {
        diagnostics->Error(c->GetLineNum(), "empty <rate>", "a number or a rate expression");
      }
    }
    if (const XMLElement* c = Child(tool, "weight")) {
      const auto w = ParseDecimal(TrimmedText(c));
      if (!w || *w <= 0) {
        diagnostics->Error(c->GetLineNum(), "weight '" + TrimmedText(c) + "' is not positive",
                           "a number > 0");
      }
      t.weight = w.value_or(1.0);
    }
    if (const XMLElement* c = Child(tool, "priority")) {
      const auto v = ParseWholeNumber(TrimmedText(c));
      if (!v) {
        diagnostics->Error(c->GetLineNum(), "priority '" + TrimmedText(c) + "' is not an integer",
                           "an integer >= 0");
      }
      t.priority = static_cast<int>(v.value_or(1));
    }
  }
  draft->transitions.push_back(std::move(pending));
}

ArcKind ReadArcType(const XMLElement* type, Diagnostics* diagnostics) {
  if (type == nullptr) return ArcKind::kNormal;
  std::string value = Attribute(type, "value");
  if (value.empty()) value = TrimmedText(Child(type, "text"));
  if (value.empty()) value = TrimmedText(type);
  if (value == "normal" || value.empty()) return ArcKind::kNormal;
  if (value == "inhibitor") return ArcKind::kInhibitor;
  diagnostics->Error(type->GetLineNum(), "unsupported arc type '" + value + "'",
                     "normal or inhibitor");
  return ArcKind::kNormal;
}

void ReadArc(const XMLElement* e, const std::string& page, NetDraft* draft,
             Diagnostics* diagnostics) {
  PendingArc pending;
  Arc& a = pending.arc;
  a.id = Attribute(e, "id");
  a.source_line = e->GetLineNum();
  a.page_id = page;
  pending.source = Attribute(e, "source");
  pending.target = Attribute(e, "target");
  if (const XMLElement* ins = Child(e, "inscription")) {
    const XMLElement* text = Child(ins, "text");
    const int line = text != nullptr ? text->GetLineNum() : ins->GetLineNum();
    if (const auto w = ParseTokenCount(TrimmedText(text), 1, "arc weight", line, diagnostics)) {
      a.weight = *w;
    }
  }
  for (const XMLElement* pos : Children(Child(e, "graphics"), "position")) {
    if (const auto p = ReadPoint(pos, diagnostics)) a.waypoints.push_back(ArcPoint{*p, false});
  }
  // Accept PIPE-style <type value="inhibitor"/> too, as several tools write it.
  a.kind = ReadArcType(Child(e, "type"), diagnostics);
  if (const XMLElement* tool = PetrelToolData(e)) {
    if (const XMLElement* type = Child(tool, "type")) a.kind = ReadArcType(type, diagnostics);
  }
  draft->arcs.push_back(std::move(pending));
}

void ReadPage(const XMLElement* e, const std::string& parent, NetDraft* draft,
              Diagnostics* diagnostics) {
  Page page;
  page.id = Attribute(e, "id");
  page.parent_id = parent;
  page.source_line = e->GetLineNum();
  ReadName(e, &page.name, nullptr, diagnostics);
  const std::string id = page.id;
  draft->pages.push_back(std::move(page));
  for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    const std::string_view n = LocalName(c);
    if (n == "place") {
      ReadPlace(c, id, draft, diagnostics);
    } else if (n == "transition") {
      ReadTransition(c, id, draft, diagnostics);
    } else if (n == "arc") {
      ReadArc(c, id, draft, diagnostics);
    } else if (n == "page") {
      ReadPage(c, id, draft, diagnostics);
    } else if (n == "referencePlace" || n == "referenceTransition") {
      const std::string ref = Attribute(c, "ref");
      if (ref.empty()) {
        diagnostics->Error(c->GetLineNum(), "<" + std::string(n) + "> without ref",
                           "ref=\"<id of a node>\"");
      }
      draft->references.push_back(NetDraft::Reference{Attribute(c, "id"), ref, c->GetLineNum()});
    }
    // Other elements (name, graphics, toolspecific of other tools) are not needed.
  }
}

}  // namespace

void ReadIsoDraft(const XMLElement* root, NetDraft* draft, Diagnostics* diagnostics) {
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
  const std::string& type = draft->type;
  const bool pt = type.size() >= 5 && type.compare(type.size() - 5, 5, "ptnet") == 0;
  if (!pt) {
    diagnostics->Error(net->GetLineNum(), "unsupported net type '" + type + "'",
                       std::string(kIsoPtNetType));
    return;
  }
  ReadName(net, &draft->name, nullptr, diagnostics);
  const std::vector<const XMLElement*> pages = Children(net, "page");
  if (pages.empty()) {
    diagnostics->Error(net->GetLineNum(), "<net> without <page>", "at least one <page id=...>");
    return;
  }
  for (const XMLElement* page : pages) ReadPage(page, std::string(), draft, diagnostics);
}

}  // namespace petrel::cortex::internal
