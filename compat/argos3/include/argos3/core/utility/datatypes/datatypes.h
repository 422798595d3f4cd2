#pragma once
// ARGoS3's fixed-width integer names and Real (double: ARGOS_USE_DOUBLE).
#include <cstddef>
#include <cstdint>
#include <ostream>

#include <argos3/core/config.h>

namespace argos {

using SInt8 = std::int8_t;
using UInt8 = std::uint8_t;
using SInt16 = std::int16_t;
using UInt16 = std::uint16_t;
using SInt32 = std::int32_t;
using UInt32 = std::uint32_t;
// As ARGoS3 has them (long long, not std::int64_t's long): overloads on them must match.
using SInt64 = signed long long;
using UInt64 = unsigned long long;
using Real = double;

// 8-bit integers print as numbers, not characters.
inline std::ostream& operator<<(std::ostream& c_os, const UInt8 un_value) {
  return c_os << static_cast<unsigned int>(un_value);
}
inline std::ostream& operator<<(std::ostream& c_os, const SInt8 n_value) {
  return c_os << static_cast<int>(n_value);
}

}  // namespace argos
