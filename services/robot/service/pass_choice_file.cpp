#include "pass_choice_file.h"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace petrel::services {

namespace {

using json = nlohmann::json;

[[noreturn]] void Bad(const std::string& path, const std::string& field, const std::string& what,
                      const std::string& expected) {
  throw std::runtime_error(path + ": " + field + ": " + what + " (expected " + expected + ")");
}

}  // namespace

std::shared_ptr<const wisdom::PassChoiceTable> ReadPassChoiceTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path +
                             ": cannot open the pass-choice table (expected the file "
                             "cortex/nets/analysis/pass_choice.py writes)");
  }
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
  if (!j.is_object()) Bad(path, "(top)", "not an object", "a JSON object");
  auto table = std::make_shared<wisdom::PassChoiceTable>();
  table->source = path;
  const auto horizon = j.find("horizon_s");
  if (horizon == j.end() || !horizon->is_number() || horizon->get<double>() <= 0.0) {
    Bad(path, "horizon_s", horizon == j.end() ? "missing" : horizon->dump(),
        "a number of seconds > 0");
  }
  table->horizon_s = horizon->get<double>();
  const auto cells = j.find("cells");
  std::string names;
  for (int c = 0; c < wisdom::kPassCells; ++c) {
    names += std::string(c ? ", " : "") + wisdom::PassCellName(c);
  }
  if (cells == j.end() || !cells->is_array() ||
      cells->size() != static_cast<std::size_t>(wisdom::kPassCells)) {
    Bad(path, "cells", cells == j.end() ? "missing" : cells->dump(), "[" + names + "]");
  }
  for (int c = 0; c < wisdom::kPassCells; ++c) {
    const json& name = (*cells)[static_cast<std::size_t>(c)];
    if (!name.is_string() || name.get<std::string>() != wisdom::PassCellName(c)) {
      Bad(path, "cells[" + std::to_string(c) + "]", name.dump(),
          std::string("\"") + wisdom::PassCellName(c) + "\" (the order " + names + ")");
    }
  }
  const auto odds = j.find("odds");
  const auto rows = static_cast<std::size_t>(wisdom::kPassCells);
  if (odds == j.end() || !odds->is_array() || odds->size() != rows) {
    Bad(path, "odds", odds == j.end() ? "missing" : "not 6 rows", "6 rows, one per taker square");
  }
  for (std::size_t t = 0; t < rows; ++t) {
    const json& row = (*odds)[t];
    const std::string at = "odds[" + std::to_string(t) + "]";
    if (!row.is_array() || row.size() != rows) {
      Bad(path, at, "not 6 entries", "6 entries, one per receiver square");
    }
    for (std::size_t r = 0; r < rows; ++r) {
      const json& pair = row[r];
      const std::string field = at + "[" + std::to_string(r) + "]";
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number() || !pair[1].is_number()) {
        Bad(path, field, pair.dump(), "[P(short pass), P(long pass)]");
      }
      const double p_short = pair[0].get<double>(), p_long = pair[1].get<double>();
      if (!(p_short >= 0.0 && p_short <= 1.0) || !(p_long >= 0.0 && p_long <= 1.0)) {
        Bad(path, field, pair.dump(), "probabilities in [0, 1]");
      }
      table->odds[t][r] = {p_short, p_long};
    }
  }
  return table;
}

}  // namespace petrel::services
