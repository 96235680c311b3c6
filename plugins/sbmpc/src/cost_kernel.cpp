// Portable (one lane) and SSE2 (two lanes, every x86-64) variants of the cost kernel;
// the AVX2 one is in cost_kernel_avx2.cpp. See cost_kernel.hpp.
#include "pelorus/sbmpc/cost_kernel.hpp"

#if defined(__x86_64__) && defined(__SSE2__)
#include <emmintrin.h>
#define PELORUS_SBMPC_SSE2 1
#endif

namespace pelorus::sbmpc::kernel {
namespace {

struct V1 {
  static constexpr size_t kWidth = 1;
  using D = double;
  using M = bool;
  static D load(const double* p) { return *p; }
  static void store(double* p, D v) { *p = v; }
  static D set1(double x) { return x; }
  static D iota(double base) { return base; }
  static D add(D a, D b) { return a + b; }
  static D sub(D a, D b) { return a - b; }
  static D mul(D a, D b) { return a * b; }
  static D div(D a, D b) { return a / b; }
  static D sqrt(D a) { return __builtin_sqrt(a); }
  static D neg(D a) { return -a; }
  static D minv(D a, D b) { return a < b ? a : b; }
  static D maxv(D a, D b) { return a > b ? a : b; }
  static M lt(D a, D b) { return a < b; }
  static M le(D a, D b) { return a <= b; }
  static M gt(D a, D b) { return a > b; }
  static M ngt(D a, D b) { return !(a > b); }
  static M mand(M a, M b) { return a && b; }
  static M mor(M a, M b) { return a || b; }
  static M mandnot(M a, M b) { return !a && b; }
  static D sel(M m, D a, D b) { return m ? b : a; }
  static int bits(M m) { return m ? 1 : 0; }
};

#include "cost_kernel.inc"

#ifdef PELORUS_SBMPC_SSE2
struct V2 {
  static constexpr size_t kWidth = 2;
  using D = __m128d;
  using M = __m128d;
  static D load(const double* p) { return _mm_loadu_pd(p); }
  static void store(double* p, D v) { _mm_storeu_pd(p, v); }
  static D set1(double x) { return _mm_set1_pd(x); }
  static D iota(double base) { return _mm_set_pd(base + 1.0, base); }
  static D add(D a, D b) { return _mm_add_pd(a, b); }
  static D sub(D a, D b) { return _mm_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm_mul_pd(a, b); }
  static D div(D a, D b) { return _mm_div_pd(a, b); }
  static D sqrt(D a) { return _mm_sqrt_pd(a); }
  static D neg(D a) { return _mm_xor_pd(a, _mm_set1_pd(-0.0)); }
  static D minv(D a, D b) { return _mm_min_pd(a, b); }
  static D maxv(D a, D b) { return _mm_max_pd(a, b); }
  static M lt(D a, D b) { return _mm_cmplt_pd(a, b); }
  static M le(D a, D b) { return _mm_cmple_pd(a, b); }
  static M gt(D a, D b) { return _mm_cmpgt_pd(a, b); }
  static M ngt(D a, D b) { return _mm_cmpngt_pd(a, b); }
  static M mand(M a, M b) { return _mm_and_pd(a, b); }
  static M mor(M a, M b) { return _mm_or_pd(a, b); }
  static M mandnot(M a, M b) { return _mm_andnot_pd(a, b); }
  static D sel(M m, D a, D b) { return _mm_or_pd(_mm_and_pd(m, b), _mm_andnot_pd(m, a)); }
  static int bits(M m) { return _mm_movemask_pd(m); }
};
#endif

}  // namespace

void obstacle_cost_scalar(const ObstacleIn& in, BranchAcc& acc) {
  obstacle_cost_impl<V1>(in, acc);
}

#ifdef PELORUS_SBMPC_SSE2
void obstacle_cost_sse2(const ObstacleIn& in, BranchAcc& acc) {
  obstacle_cost_impl<V2>(in, acc);
}
bool have_sse2() {
  return true;
}
#else
void obstacle_cost_sse2(const ObstacleIn& in, BranchAcc& acc) {
  obstacle_cost_impl<V1>(in, acc);
}
bool have_sse2() {
  return false;
}
#endif

}  // namespace pelorus::sbmpc::kernel
