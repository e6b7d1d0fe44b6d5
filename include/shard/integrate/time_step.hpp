#pragma once
// Time-step limits besides the Courant condition computed in the force sums:
//   force:  dt <= f sqrt(h_i / |a_i|)      (Monaghan 1992, ARA&A 30, 543, sec. 10)
//   growth: dt_{n+1} <= g dt_n
#include <cstddef>

namespace shard::integrate {

double force_limited_dt(int dim, const double* a, const double* h, std::size_t n, double factor);

} // namespace shard::integrate
