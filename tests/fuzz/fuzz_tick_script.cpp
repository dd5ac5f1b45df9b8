// Tick scripts (pnet run --script): any bytes either parse or throw a
// LoadError naming the input and a line.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "petrel/cortex/tick_script.h"

using namespace petrel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const cortex::TickScript s = cortex::ParseTickScript(text, fuzz::kInputName);
    int last = 0;
    for (const cortex::ScriptTick& t : s.ticks) {
      PETREL_FUZZ_CHECK(t.line > last && t.repeat >= 1, std::to_string(t.line));
      last = t.line;
    }
  } catch (const cortex::LoadError& e) {
    fuzz::CheckLoadError(e);
  }
  return 0;
}
