// PNML (ISO and PIPE2; the dialect is detected from the content, so one entry
// point, built twice with the dialect's seeds and dictionary): any bytes either
// load as a net or throw a LoadError naming the input and lines; a net that
// loads writes back in its dialect and reads back with the same places,
// transitions and arcs.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "petrel/cortex/pnml.h"

using namespace petrel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const bool validate : {false, true}) {
    cortex::PnmlReadOptions options;
    options.validate = validate;
    cortex::PnmlDocument doc;
    try {
      doc = cortex::ReadPnmlString(text, fuzz::kInputName, options);
    } catch (const cortex::LoadError& e) {
      fuzz::CheckLoadError(e);
      continue;
    }
    const std::string written = cortex::WritePnml(doc.net, doc.dialect);
    cortex::PnmlReadOptions plain;
    plain.validate = false;
    cortex::PnmlDocument back;
    try {
      back = cortex::ReadPnmlString(written, fuzz::kInputName, plain);
    } catch (const cortex::LoadError& e) {
      fuzz::Fail("a net read back from WritePnml()", e.what());
    }
    PETREL_FUZZ_CHECK(back.dialect == doc.dialect, written);
    PETREL_FUZZ_CHECK(back.net.places().size() == doc.net.places().size(), written);
    PETREL_FUZZ_CHECK(back.net.transitions().size() == doc.net.transitions().size(), written);
    PETREL_FUZZ_CHECK(back.net.arcs().size() == doc.net.arcs().size(), written);
  }
  return 0;
}
