#pragma once
// Wall-clock timing: seconds on a monotonic clock, and a scope's seconds added to an accumulator.
#include <chrono>

namespace shard::core {

// Seconds since an arbitrary fixed origin (std::chrono::steady_clock).
inline double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class ScopedTimer {
public:
  explicit ScopedTimer(double& accumulator) : acc_(accumulator), t0_(wall_seconds()) {}
  ~ScopedTimer() { acc_ += wall_seconds() - t0_; }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
  double& acc_;
  double t0_;
};

} // namespace shard::core
