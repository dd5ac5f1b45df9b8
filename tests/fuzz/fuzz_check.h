#pragma once
// What every fuzz target checks besides the sanitizers: a rejected input gets
// an error naming the input and where, and an accepted one keeps the format's
// invariants. A failed check aborts, so libFuzzer keeps the input.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "petrel/cortex/diagnostic.h"

namespace petrel::fuzz {

/// The name the targets give their input, for the messages.
inline constexpr const char* kInputName = "fuzz-input";

[[noreturn]] inline void Fail(const char* check, const std::string& detail) {
  std::fprintf(stderr, "fuzz check failed: %s\n  %s\n", check, detail.c_str());
  std::abort();
}

#define PETREL_FUZZ_CHECK(cond, detail)                 \
  do {                                                  \
    if (!(cond)) ::petrel::fuzz::Fail(#cond, (detail)); \
  } while (false)

/// A message that starts with "fuzz-input:" and says more than that.
inline void CheckNamesInput(const std::string& what) {
  const std::string prefix = std::string(kInputName) + ":";
  PETREL_FUZZ_CHECK(what.rfind(prefix, 0) == 0 && what.size() > prefix.size() + 8, what);
}

/// Every diagnostic of a LoadError names the input and a line, and says what is wrong.
inline void CheckLoadError(const cortex::LoadError& e) {
  PETREL_FUZZ_CHECK(!e.diagnostics().empty(), e.what());
  for (const cortex::Diagnostic& d : e.diagnostics()) {
    PETREL_FUZZ_CHECK(d.file == kInputName, d.ToString());
    PETREL_FUZZ_CHECK(d.line >= 1, d.ToString());
    PETREL_FUZZ_CHECK(!d.message.empty(), d.ToString());
  }
  CheckNamesInput(e.what());
}

}  // namespace petrel::fuzz
