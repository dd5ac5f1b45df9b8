// Every topic's sample from the wire: CDR bytes deserialised into the
// generated type and converted to the plain type (comms::DecodeCdr, what a
// recording's reader and replay use; the bus's readers convert the same way).
// Input: byte 0 picks the topic, the rest is the CDR with its encapsulation.
// Bytes that are no sample throw CommsError; nothing else may happen.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "petrel/comms/errors.h"
#include "petrel/comms/recording.h"
#include "petrel/comms/topics.h"

using namespace petrel;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto topic = static_cast<comms::TopicId>(data[0] % comms::kNumTopics);
  comms::VisitTopicType(topic, [&](auto sample) {
    using T = decltype(sample);
    try {
      sample = comms::DecodeCdr<T>(data + 1, size - 1);
    } catch (const comms::CommsError& e) {
      const std::string what = e.what();
      PETREL_FUZZ_CHECK(what.find("not a CDR sample") != std::string::npos ||
                            what.find("not a good sample") != std::string::npos,
                        what);
    }
    return 0;
  });
  return 0;
}
