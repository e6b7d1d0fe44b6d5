#pragma once
// Counter-based random numbers: every draw depends only on (run seed, global particle id,
// stream), so that a particle draws the same numbers on any rank count, in any order and after
// a restart. The key is a SplitMix64 hash of the three; CounterRng turns a key into a GSL
// generator (a SplitMix64 sequence, Steele, Lea & Flood 2014) for GSL's distributions.
#include <cstdint>

#include <gsl/gsl_rng.h>

namespace shard::core {

// Streams in use, so that no two consumers of the same particle share draws.
enum class RandomStream : std::uint64_t {
  lattice_jitter = 0, // + the coordinate (0, 1, 2)
  flaws = 16,
  benz_asphaug_flaws = 17, // + the material index
  fracture_threshold = 18,
};

std::uint64_t counter_key(std::uint64_t seed, std::int64_t id, std::uint64_t stream);

// A uniform deviate in [0, 1) from the key of (seed, id, stream).
double counter_uniform(std::uint64_t seed, std::int64_t id, std::uint64_t stream);

class CounterRng {
public:
  explicit CounterRng(std::uint64_t key);
  ~CounterRng();
  CounterRng(const CounterRng&) = delete;
  CounterRng& operator=(const CounterRng&) = delete;
  gsl_rng* get() const { return rng_; }

private:
  gsl_rng* rng_;
};

} // namespace shard::core
