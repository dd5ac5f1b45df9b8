#pragma once
// Test-only: CDR bytes of generated (IDL) samples, as a writer that bypasses
// Petrel's Writer (and its checks) would send them. For comms' own tests,
// which may see the generated types.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "conversions.h"

namespace petrel::comms::testing {

/// The CDR (with its encapsulation header) of @p wire, the wire type of the
/// plain type @p Plain. The generated serialiser does not check bounds: a
/// sequence over its bound goes out as it is.
template <typename Plain>
std::vector<std::uint8_t> CdrOf(const typename internal::WireType<Plain>::Type& wire) {
  typename internal::WireType<Plain>::PubSubType type;
  auto& w = const_cast<typename internal::WireType<Plain>::Type&>(wire);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&w)());
  if (!type.serialize(&w, &payload)) throw std::runtime_error("the sample does not serialise");
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

/// @p cdr with the string that starts the sample (its first member, e.g. a
/// team name) 8 characters longer: a string over its bound, which a
/// fixed_string cannot hold. 8 keeps the alignment of every later member.
inline std::vector<std::uint8_t> LengthenFirstString(std::vector<std::uint8_t> cdr) {
  std::uint32_t length = 0;  // includes the NUL; little endian, as Fast DDS writes here
  std::memcpy(&length, cdr.data() + 4, 4);
  const std::size_t nul = 8 + length - 1;
  cdr.insert(cdr.begin() + static_cast<std::ptrdiff_t>(nul), 8, static_cast<std::uint8_t>('x'));
  length += 8;
  std::memcpy(cdr.data() + 4, &length, 4);
  return cdr;
}

}  // namespace petrel::comms::testing
