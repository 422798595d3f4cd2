#pragma once
// Random streams. Every random number in swarmanoid comes from a stream derived from the
// experiment seed and a stable name ("fb3/controller", "fb3/footbot_proximity",
// "distribute/0"): no global generator, no wall-clock seed. The generator is xoshiro256**
// seeded through splitmix64, and the distributions are written here (not std::), so that a
// stream gives the same numbers on every compiler and architecture (x86-64 and the robot's ARM).
#include <cstdint>
#include <string_view>

namespace swarmanoid {

class RandomStream {
 public:
  RandomStream() : RandomStream(0, "") {}
  RandomStream(std::uint64_t experiment_seed, std::string_view name);

  // 64 random bits.
  std::uint64_t Next();
  // Uniform in [0, 1).
  double Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  // Uniform in [min, max).
  double Uniform(double min, double max) { return min + (max - min) * Uniform01(); }
  // Uniform integer in [min, max] (both included).
  std::int64_t UniformInt(std::int64_t min, std::int64_t max);
  // Normal with given mean and standard deviation (Box-Muller).
  double Gaussian(double mean, double stddev);
  // True with probability p.
  bool Bernoulli(double p) { return Uniform01() < p; }

  // Re-seeds to the state the stream had when constructed.
  void Reset();

  std::uint64_t Seed() const { return seed_; }

 private:
  std::uint64_t seed_;  // combined (experiment seed, name) seed
  std::uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// FNV-1a of a name, the stable part of a stream's seed.
std::uint64_t HashName(std::string_view name);

}  // namespace swarmanoid
