#pragma once
/// @file
/// The team's nets as SVG drawings for the page: each PNML file of a folder
/// drawn by cortex's dot writer through Graphviz, with no tokens (the page
/// draws the live marking), and the map from place names to the drawing's
/// node names (`p<index>`, the `<title>` of each node in Graphviz's SVG).

#include <atomic>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "petrel/cortex/net.h"

namespace petrel::view {

class NetDrawings {
 public:
  /// Reads every `*.pnml` file in @p dir. A file that does not load is left
  /// out with a warning on stderr naming it.
  /// @throws std::invalid_argument if @p dir is not a readable folder.
  explicit NetDrawings(const std::string& dir);

  /// Names of the nets found (each net's name and its file's stem).
  std::vector<std::string> Names() const;
  /// The SVG drawing of the net @p name (net or file name); nullopt if there is
  /// none. Drawn on first use, then kept. Thread-safe.
  /// @throws std::runtime_error if Graphviz fails.
  std::optional<std::string> Svg(const std::string& name);
  /// {"net", "file", "places": [{"node": "p0", "id", "name"}...]} of the net
  /// @p name; nullopt if there is none. Thread-safe.
  std::optional<nlohmann::json> Places(const std::string& name) const;
  /// Draws every net not drawn yet (Graphviz takes a while for the large
  /// ones), so that the page need not wait; returns early once @p stop is set.
  /// A net that fails to draw is reported on stderr and left for Svg().
  void DrawAll(const std::atomic<bool>& stop);

 private:
  struct Entry {
    cortex::PetriNet net;
    std::string file;
  };
  std::vector<Entry> entries_;
  std::map<std::string, std::size_t> by_name_;
  std::mutex mutex_;
  std::map<std::size_t, std::string> svg_cache_;
};

}  // namespace petrel::view
