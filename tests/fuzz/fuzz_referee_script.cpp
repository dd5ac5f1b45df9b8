// Referee scripts (petrel-refbox --script, petrel-referee --script): any bytes
// either parse to commands at finite, non-decreasing times or throw an
// invalid_argument naming the input and a line.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.h"
#include "referee_script.h"

using namespace petrel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto script = services::ParseRefereeScript(text, fuzz::kInputName);
    double last = 0.0;
    for (const services::ScriptedCommand& c : script) {
      const std::string where = "line " + std::to_string(c.line);
      PETREL_FUZZ_CHECK(std::isfinite(c.at_s) && c.at_s >= last, where);
      PETREL_FUZZ_CHECK(c.command.robot >= -1 && c.command.robot <= 255, where);
      if (c.ball_at) {
        PETREL_FUZZ_CHECK(std::isfinite(c.ball_at->x) && std::isfinite(c.ball_at->y), where);
      }
      last = c.at_s;
    }
  } catch (const std::invalid_argument& e) {
    fuzz::CheckNamesInput(e.what());
  }
  return 0;
}
