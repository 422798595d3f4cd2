#include "common/utility/random.h"

#include <cmath>

namespace swarmanoid {
namespace {

std::uint64_t SplitMix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

std::uint64_t HashName(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

RandomStream::RandomStream(std::uint64_t experiment_seed, std::string_view name) {
  std::uint64_t x = experiment_seed;
  seed_ = SplitMix64(x) ^ HashName(name);
  Reset();
}

void RandomStream::Reset() {
  std::uint64_t x = seed_;
  for (auto& s : s_) s = SplitMix64(x);
  has_spare_ = false;
}

std::uint64_t RandomStream::Next() {
  const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = Rotl(s_[3], 45);
  return result;
}

std::int64_t RandomStream::UniformInt(std::int64_t min, std::int64_t max) {
  const std::uint64_t span = static_cast<std::uint64_t>(max - min) + 1;
  if (span == 0) return static_cast<std::int64_t>(Next());  // the full 64-bit range
  // Rejection sampling keeps the distribution exactly uniform.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
  std::uint64_t r;
  do r = Next(); while (r >= limit);
  return min + static_cast<std::int64_t>(r % span);
}

double RandomStream::Gaussian(double mean, double stddev) {
  if (has_spare_) {
    has_spare_ = false;
    return mean + stddev * spare_;
  }
  // Polar Box-Muller: needs only log and sqrt, which are correctly rounded on both targets.
  double u, v, s;
  do {
    u = 2.0 * Uniform01() - 1.0;
    v = 2.0 * Uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double k = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * k;
  has_spare_ = true;
  return mean + stddev * u * k;
}

}  // namespace swarmanoid
