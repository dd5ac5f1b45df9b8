#include "net_drawings.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "petrel/cortex/dot_writer.h"
#include "petrel/cortex/pnml.h"
#include "petrel/tools/dot_svg.h"

namespace petrel::view {

NetDrawings::NetDrawings(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw std::invalid_argument("--nets: '" + dir + "' is not a folder");
  }
  std::vector<fs::path> files;
  for (const auto& item : fs::directory_iterator(dir, ec)) {
    if (item.path().extension() == ".pnml") files.push_back(item.path());
  }
  if (ec) throw std::invalid_argument("--nets: cannot read '" + dir + "': " + ec.message());
  std::sort(files.begin(), files.end());
  cortex::PnmlReadOptions read;
  read.validate = false;  // drawings only: any net that parses
  for (const fs::path& file : files) {
    try {
      cortex::PnmlDocument doc = cortex::ReadPnmlFile(file.string(), read);
      const std::size_t index = entries_.size();
      by_name_.emplace(doc.net.name(), index);
      by_name_.emplace(file.stem().string(), index);
      entries_.push_back({std::move(doc.net), file.string()});
    } catch (const std::exception& e) {
      spdlog::warn("net {} left out: {}", file.string(), e.what());
    }
  }
}

std::vector<std::string> NetDrawings::Names() const {
  std::vector<std::string> names;
  for (const auto& [name, index] : by_name_) names.push_back(name);
  return names;
}

std::optional<std::string> NetDrawings::Svg(const std::string& name) {
  const auto it = by_name_.find(name);
  if (it == by_name_.end()) return std::nullopt;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto cached = svg_cache_.find(it->second);
    if (cached != svg_cache_.end()) return cached->second;
  }
  const cortex::PetriNet& net = entries_[it->second].net;
  const cortex::Marking empty(net.num_places());
  cortex::DotOptions options;
  options.marking = &empty;  // the page draws the live tokens
  options.legend = false;
  std::string svg = tools::DotToSvg(cortex::WriteDot(net, options));
  std::lock_guard<std::mutex> lock(mutex_);
  return svg_cache_.emplace(it->second, std::move(svg)).first->second;
}

void NetDrawings::DrawAll(const std::atomic<bool>& stop) {
  for (const Entry& entry : entries_) {
    if (stop) return;
    try {
      Svg(entry.net.name());
    } catch (const std::exception& e) {
      spdlog::warn("drawing {}: {}", entry.file, e.what());
    }
  }
}

std::optional<nlohmann::json> NetDrawings::Places(const std::string& name) const {
  const auto it = by_name_.find(name);
  if (it == by_name_.end()) return std::nullopt;
  const Entry& entry = entries_[it->second];
  nlohmann::json places = nlohmann::json::array();
  for (int i = 0; i < entry.net.num_places(); ++i) {
    const cortex::Place& p = entry.net.place(cortex::PlaceId(i));
    // The node name cortex::WriteDot gives place i.
    places.push_back({{"node", "p" + std::to_string(i)}, {"id", p.id}, {"name", p.name}});
  }
  return nlohmann::json{{"net", entry.net.name()}, {"file", entry.file}, {"places", places}};
}

}  // namespace petrel::view
