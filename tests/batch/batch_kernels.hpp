// The batch mathematics of one SIMD target (batch_kernels.cpp, compiled once per target with its
// flags), reached through plain arrays so that test_batch_math.cpp compares every lane with the
// scalar evaluation compiled with the project's own flags. Nothing with external linkage but
// the Target object comes from a target's file: an inline function compiled there with, say,
// AVX-512 and kept by the linker for everyone would fault on a CPU without it.
#pragma once

#include <cstddef>

#include <sgfpt/plant/pendulum_params.hpp>

namespace sgfpt::batch_test {

// The targets, in xsimd's names; whether this CPU runs one is asked by code compiled without
// the target's flags (test_batch_math.cpp), which is why it is not a member.
enum class Isa { sse2, fma3_avx2, avx512f };

struct Target {
  const char* name;
  Isa isa;
  std::size_t lanes;
  // n (a multiple of lanes) evaluations of pendulum_acceleration (docs/model.md §1): the
  // accelerations and the singular mask of each.
  void (*pendulum)(const PlantParams& p, std::size_t n, const double* q1, const double* dq1,
                   const double* dq2, const double* Q1, const double* Q2, double* a1, double* a2,
                   bool* singular);
  // F(x) of atanh_tanh (D) and of tanh_generated (K, D), with in_domain.
  void (*atanh_tanh)(double D, std::size_t n, const double* x, double* y, bool* in_domain);
  void (*tanh_generated)(double K, double D, std::size_t n, const double* x, double* y, bool* in_domain);
  // The triangle membership of the node at center (spacing h), and min / max of x and y.
  void (*triangle)(double center, double h, std::size_t n, const double* x, double* mu);
  void (*min_max)(std::size_t n, const double* x, const double* y, double* lo, double* hi);
};

extern const Target kSse2, kAvx2, kAvx512;

}  // namespace sgfpt::batch_test
