// AVX2 variant of the cost kernel (four lanes), compiled for AVX2 inside this file only and
// chosen at run time (have_avx2); see cost_kernel.hpp. AVX2 without FMA: a fused
// multiply-add would round differently from the other variants.
#include "pelorus/sbmpc/cost_kernel.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>

namespace pelorus::sbmpc::kernel {
namespace {

#pragma GCC push_options
#pragma GCC target("avx2,no-fma")

struct V4 {
  static constexpr size_t kWidth = 4;
  using D = __m256d;
  using M = __m256d;
  static D load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, D v) { _mm256_storeu_pd(p, v); }
  static D set1(double x) { return _mm256_set1_pd(x); }
  static D iota(double base) { return _mm256_set_pd(base + 3.0, base + 2.0, base + 1.0, base); }
  static D add(D a, D b) { return _mm256_add_pd(a, b); }
  static D sub(D a, D b) { return _mm256_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm256_mul_pd(a, b); }
  static D div(D a, D b) { return _mm256_div_pd(a, b); }
  static D sqrt(D a) { return _mm256_sqrt_pd(a); }
  static D neg(D a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
  static D minv(D a, D b) { return _mm256_min_pd(a, b); }
  static D maxv(D a, D b) { return _mm256_max_pd(a, b); }
  static M lt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static M le(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
  static M gt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static M ngt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_NGT_UQ); }
  static M mand(M a, M b) { return _mm256_and_pd(a, b); }
  static M mor(M a, M b) { return _mm256_or_pd(a, b); }
  static M mandnot(M a, M b) { return _mm256_andnot_pd(a, b); }
  static D sel(M m, D a, D b) { return _mm256_or_pd(_mm256_and_pd(m, b), _mm256_andnot_pd(m, a)); }
  static int bits(M m) { return _mm256_movemask_pd(m); }
};

#include "cost_kernel.inc"

void avx2_entry(const ObstacleIn& in, BranchAcc& acc) {
  obstacle_cost_impl<V4>(in, acc);
}

#pragma GCC pop_options

}  // namespace

void obstacle_cost_avx2(const ObstacleIn& in, BranchAcc& acc) {
  avx2_entry(in, acc);
}

bool have_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}

}  // namespace pelorus::sbmpc::kernel

#else

namespace pelorus::sbmpc::kernel {
void obstacle_cost_avx2(const ObstacleIn& in, BranchAcc& acc) {
  obstacle_cost_sse2(in, acc);
}
bool have_avx2() {
  return false;
}
}  // namespace pelorus::sbmpc::kernel

#endif
