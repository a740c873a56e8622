// SPDX-License-Identifier: Apache-2.0
// FNV-1a 64 (Fowler, Noll & Vo; IETF draft-eastlake-fnv): a fast hash of a byte string that
// detects damaged data (a flipped byte, a cut or grown array). It is no defence against a
// deliberate edit, which can recompute it. In Python:
//   h = 0xcbf29ce484222325
//   for b in data: h = ((h ^ b) * 0x100000001b3) % 2**64
#pragma once
#include <cstddef>
#include <cstdint>

namespace shatter {

// The hash of the bytes added so far.
class Fnv1a64 {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) value_ = (value_ ^ b[i]) * kPrime;
  }
  std::uint64_t value() const { return value_; }

 private:
  static constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  static constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::uint64_t value_ = kOffsetBasis;
};

inline std::uint64_t fnv1a64(const void* data, std::size_t bytes) {
  Fnv1a64 h;
  h.add(data, bytes);
  return h.value();
}

}  // namespace shatter
