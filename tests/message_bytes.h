// Test helpers for hostile-input tests: the encoded bytes of a message, and
// a big-endian 32-bit field (LCM's string lengths and array counts) set to
// any value.
#pragma once

#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace helmsman::test {

using Bytes = std::vector<uint8_t>;

// Offset of the run_id length in every message type that travels alone:
// after the type hash (8 bytes) and utime (8 bytes).
constexpr std::size_t kRunIdLengthAt = 16;

template <class M>
Bytes encode_bytes(const M& m) {
  Bytes b(static_cast<std::size_t>(m.getEncodedSize()));
  REQUIRE(m.encode(b.data(), 0, static_cast<int>(b.size())) == static_cast<int>(b.size()));
  return b;
}

inline void set_int32(Bytes& b, std::size_t at, int32_t v) {
  const auto u = static_cast<uint32_t>(v);
  for (std::size_t i = 0; i < 4 && at + i < b.size(); ++i) b[at + i] = static_cast<uint8_t>(u >> (24 - 8 * i));
}

}  // namespace helmsman::test
