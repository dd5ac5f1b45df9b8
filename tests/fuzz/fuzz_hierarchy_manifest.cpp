// The hierarchy manifest (robot.yaml of a team's nets): any bytes either parse
// or throw a LoadError naming the input and a line.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "petrel/cortex/hierarchy_manifest.h"

using namespace petrel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const cortex::HierarchyManifest m =
        cortex::ParseHierarchyManifest(text, fuzz::kInputName, "/nets");
    PETREL_FUZZ_CHECK(!m.root.empty(), "a manifest without a root was accepted");
    PETREL_FUZZ_CHECK(m.source == fuzz::kInputName, m.source);
  } catch (const cortex::LoadError& e) {
    fuzz::CheckLoadError(e);
  }
  return 0;
}
