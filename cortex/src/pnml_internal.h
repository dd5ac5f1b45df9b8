#pragma once
// Private to the PNML reader and writer: XML helpers and the net under
// construction, collected in full before anything is built so that every
// problem is reported and nothing is half-loaded.

#include <tinyxml2.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "petrel/cortex/diagnostic.h"
#include "petrel/cortex/net.h"

namespace petrel::cortex::internal {

inline constexpr std::string_view kPetrelTool = "petrel";
inline constexpr std::string_view kIsoNamespace = "http://www.pnml.org/version-2009/grammar/pnml";
inline constexpr std::string_view kIsoPtNetType = "http://www.pnml.org/version-2009/grammar/ptnet";

/// The element name without a namespace prefix ("pnml:place" -> "place").
std::string_view LocalName(const tinyxml2::XMLElement* e);
/// The first child element whose local name is @p name, or null.
const tinyxml2::XMLElement* Child(const tinyxml2::XMLElement* e, std::string_view name);
/// All child elements with local name @p name, in document order.
std::vector<const tinyxml2::XMLElement*> Children(const tinyxml2::XMLElement* e,
                                                  std::string_view name);
/// The trimmed text of @p e (empty if it has none).
std::string TrimmedText(const tinyxml2::XMLElement* e);
/// An attribute, or empty.
std::string Attribute(const tinyxml2::XMLElement* e, const char* name);
/// Trims ASCII whitespace.
std::string_view Trim(std::string_view s);

/// Parses a whole decimal integer (no sign, no fraction). nullopt otherwise.
std::optional<long long> ParseWholeNumber(std::string_view s);
/// Parses a decimal number (std::from_chars general format). nullopt otherwise.
std::optional<double> ParseDecimal(std::string_view s);
/// Formats @p v as the shortest decimal that reads back as it.
std::string FormatDecimal(double v);

/// Collects diagnostics for one file.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  void Error(int line, std::string message, std::string expected = {}) {
    list_.push_back(MakeError(file_, line, std::move(message), std::move(expected)));
  }
  void Warning(int line, std::string message, std::string expected = {}) {
    list_.push_back(MakeWarning(file_, line, std::move(message), std::move(expected)));
  }
  std::vector<Diagnostic>& list() { return list_; }
  bool has_errors() const { return HasErrors(list_); }

 private:
  std::string file_;
  std::vector<Diagnostic> list_;
};

/// Reads a token count written `3` or PIPE2's `Default,3`. Reports bad text
/// at @p line as "<what> '<text>' ..." and returns nullopt.
std::optional<int> ParseTokenCount(std::string_view text, int minimum, const char* what, int line,
                                   Diagnostics* diagnostics);

/// A graphics point `<position x=".." y=".."/>` (any element with x and y);
/// nullopt without @p e, or, reported, without numeric x and y.
std::optional<Point> ReadPoint(const tinyxml2::XMLElement* e, Diagnostics* diagnostics);

/// An arc as written, before its ends are resolved.
struct PendingArc {
  Arc arc;  // place/transition unset
  std::string source;
  std::string target;
};

/// A transition as written, before its rate is parsed (it may name places
/// defined further down the file).
struct PendingTransition {
  Transition transition;
  std::string rate_text;
  int rate_line = 0;
};

/// Everything read from one file, built into a PetriNet only when complete.
struct NetDraft {
  std::string id;
  std::string name;
  std::string type;
  std::vector<Page> pages;
  std::vector<Place> places;
  std::vector<PendingTransition> transitions;
  std::vector<PendingArc> arcs;
  /// ISO reference nodes (referencePlace, referenceTransition).
  struct Reference {
    std::string id;
    std::string ref;  // the node it stands for
    int line = 0;
  };
  std::vector<Reference> references;
};

/// Builds @p draft into a net, reporting duplicate ids, dangling arcs and bad
/// rate expressions. Returns nullopt when any error was reported.
std::optional<PetriNet> BuildNet(NetDraft draft, Diagnostics* diagnostics);

/// Dialect readers: fill @p draft from the document root.
void ReadIsoDraft(const tinyxml2::XMLElement* root, NetDraft* draft, Diagnostics* diagnostics);
void ReadPipeDraft(const tinyxml2::XMLElement* root, NetDraft* draft, Diagnostics* diagnostics);

}  // namespace petrel::cortex::internal
