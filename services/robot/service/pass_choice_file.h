#pragma once
// The GSPN's pass-choice table as petrel-robot reads it (wisdom/pass_choice.h;
// written by cortex/nets/analysis/pass_choice.py).

#include <memory>
#include <string>

#include "petrel/wisdom/pass_choice.h"

namespace petrel::services {

/// Reads the JSON table at @p path: `horizon_s` (> 0), `cells` (the six squares
/// in wisdom's order) and `odds[taker][receiver] = [short, long]`, each a
/// probability in [0, 1]; other keys (the provenance) are read past.
/// @throws std::runtime_error naming the file, the field and what was expected.
std::shared_ptr<const wisdom::PassChoiceTable> ReadPassChoiceTable(const std::string& path);

}  // namespace petrel::services
