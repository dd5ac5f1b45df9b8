// Tests for comms::DecodeCdr (comms/src/recording.cpp): bytes that are no
// sample are refused with a CommsError, whatever their length.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "petrel/comms/errors.h"
#include "petrel/comms/recording.h"
#include "petrel/wisdom/referee_command.h"

namespace petrel::comms {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Found by tests/fuzz (fuzz_cdr): zero bytes reached memcpy with the null
// buffer of an empty payload (undefined behaviour).
TEST(DecodeCdrTest, FewerBytesThanTheEncapsulationAreRefused) {
  const std::uint8_t header[4] = {0x00, 0x01, 0x00, 0x00};
  for (std::size_t size = 0; size < 4; ++size) {
    EXPECT_THAT([&] { (void)DecodeCdr<wisdom::RefereeCommand>(header, size); },
                ThrowsMessage<CommsError>(HasSubstr("are not a CDR sample of")))
        << size << " bytes";
  }
}

TEST(DecodeCdrTest, ASampleThatEndsEarlyIsRefused) {
  // A RefereeCommand's kind, then a string length that runs past the end.
  const std::vector<std::uint8_t> bytes = {0x00, 0x01, 0x00, 0x00, 21, 0, 0, 0, 200, 0, 0, 0, 'c'};
  EXPECT_THAT([&] { (void)DecodeCdr<wisdom::RefereeCommand>(bytes.data(), bytes.size()); },
              ThrowsMessage<CommsError>(HasSubstr("13 bytes are not a good sample")));
}

}  // namespace
}  // namespace petrel::comms
