#pragma once
// Applies M(D, Shape) to every (dimension, kernel shape) pair the solver is built for; used for
// explicit template instantiation.
#define SHARD_FOR_EACH_KERNEL(M)                                                                   \
  M(1, CubicSpline)                                                                                \
  M(2, CubicSpline)                                                                                \
  M(3, CubicSpline)                                                                                \
  M(1, WendlandC2)                                                                                 \
  M(2, WendlandC2)                                                                                 \
  M(3, WendlandC2)                                                                                 \
  M(1, WendlandC4)                                                                                 \
  M(2, WendlandC4)                                                                                 \
  M(3, WendlandC4)
