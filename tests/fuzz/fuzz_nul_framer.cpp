// The NUL framer of the RefBox socket: bytes fed in any chunks give the
// frames of the whole stream (those within the bound), one error per
// oversized frame, and never hold more than the bound.
//
// Input: byte 0 is the bound (1..64), byte 1 seeds the chunk sizes, the rest
// is the stream.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_check.h"
#include "petrel/refbox/protocol.h"

using namespace petrel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t bound = 1 + data[0] % 64;
  unsigned chunk_seed = data[1];
  const std::string_view stream(reinterpret_cast<const char*>(data + 2), size - 2);

  // What the contract says the frames are, from the whole stream at once.
  std::vector<std::string> expected;
  std::size_t expected_oversized = 0;
  {
    std::size_t start = 0;
    while (true) {
      const std::size_t nul = stream.find('\0', start);
      const std::size_t end = nul == std::string_view::npos ? stream.size() : nul;
      const std::size_t length = end - start;
      if (length > bound) ++expected_oversized;
      if (nul == std::string_view::npos) break;
      if (length <= bound) expected.emplace_back(stream.substr(start, length));
      start = nul + 1;
    }
  }

  refbox::NulFramer framer(bound);
  std::vector<std::string> frames;
  std::vector<std::string> errors;
  std::size_t at = 0;
  while (at < stream.size()) {
    chunk_seed = chunk_seed * 1103515245u + 12345u;
    const std::size_t chunk = 1 + (chunk_seed >> 16) % 17;
    for (std::string& f : framer.Feed(stream.substr(at, chunk), &errors)) {
      frames.push_back(std::move(f));
    }
    PETREL_FUZZ_CHECK(framer.buffered() <= bound, std::to_string(framer.buffered()));
    at += chunk;
  }
  PETREL_FUZZ_CHECK(frames == expected, std::to_string(frames.size()) + " frames, expected " +
                                            std::to_string(expected.size()));
  PETREL_FUZZ_CHECK(framer.oversized_frames() == expected_oversized,
                    std::to_string(framer.oversized_frames()));
  PETREL_FUZZ_CHECK(errors.size() == expected_oversized, std::to_string(errors.size()));
  return 0;
}
