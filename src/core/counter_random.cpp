#include "shard/core/counter_random.hpp"

#include <new>

namespace shard::core {

namespace {

// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mixer.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The SplitMix64 sequence as a GSL generator type: state x, x += golden gamma, output mix(x).
struct SplitMixState {
  std::uint64_t x;
};

void splitmix_set(void* state, unsigned long seed) {
  static_cast<SplitMixState*>(state)->x = seed;
}

std::uint64_t splitmix_next(void* state) {
  auto* s = static_cast<SplitMixState*>(state);
  const std::uint64_t out = mix(s->x);
  s->x += 0x9e3779b97f4a7c15ULL;
  return out;
}

unsigned long splitmix_get(void* state) {
  return static_cast<unsigned long>(splitmix_next(state) >> 32);
}

double splitmix_get_double(void* state) {
  return static_cast<double>(splitmix_next(state) >> 11) * 0x1.0p-53;
}

const gsl_rng_type splitmix_type = {"splitmix64",          0xffffffffUL,  0,
                                    sizeof(SplitMixState), &splitmix_set, &splitmix_get,
                                    &splitmix_get_double};

} // namespace

std::uint64_t counter_key(std::uint64_t seed, std::int64_t id, std::uint64_t stream) {
  return mix(mix(mix(seed) ^ static_cast<std::uint64_t>(id)) ^ stream);
}

double counter_uniform(std::uint64_t seed, std::int64_t id, std::uint64_t stream) {
  return static_cast<double>(counter_key(seed, id, stream) >> 11) * 0x1.0p-53;
}

CounterRng::CounterRng(std::uint64_t key) : rng_(gsl_rng_alloc(&splitmix_type)) {
  if (rng_ == nullptr)
    throw std::bad_alloc();
  static_cast<SplitMixState*>(rng_->state)->x = key;
}

CounterRng::~CounterRng() {
  gsl_rng_free(rng_);
}

} // namespace shard::core
