/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: the lane types the force law is
   written over.  S holds one pair (the scalar loops and single()), P2 two
   (SSE2), P4 four (AVX, where the CPU has it).  Every lane type does the
   same IEEE operations in the same order, so a pair gets the same forces,
   bit for bit, whichever lane type computed it (no FMA: none is contracted).
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_LANES_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_LANES_H

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__SSE2__) && defined(__GNUC__)
#include <immintrin.h>
#define GRANCOH_PACKED 1
#define GRANCOH_AVX __attribute__((target("avx")))
#else
#define GRANCOH_PACKED 0
#endif

namespace LAMMPS_NS {
namespace GranCohesive {

  struct Vec3 {
    double x, y, z;
  };

  // coefficients of one type pair, packed for the force law
  struct Param {
    double kn, gamman, range, gammas, mu;
  };

  // one pair: a mask is a double with all bits set (true) or none (false), as in the packed lanes
  struct S {
    double m;
    static constexpr int LANES = 1;
    static S all(double a) { return {a}; }
    static S zero() { return {0.0}; }
    static S load(const double *p) { return {*p}; }
    static S gather(const Vec3 *a, const int *idx, double Vec3::*c) { return {a[idx[0]].*c}; }
    static S gather(const Param *const *p, double Param::*c) { return {p[0]->*c}; }
  };
  inline void store(double *p, S a)
  {
    *p = a.m;
  }
  inline S operator+(S a, S b)
  {
    return {a.m + b.m};
  }
  inline S operator-(S a, S b)
  {
    return {a.m - b.m};
  }
  inline S operator*(S a, S b)
  {
    return {a.m * b.m};
  }
  inline S operator/(S a, S b)
  {
    return {a.m / b.m};
  }
  inline S operator-(S a)
  {
    return {-a.m};
  }
  inline S sqrt(S a)
  {
    return {std::sqrt(a.m)};
  }
  inline S fabs(S a)
  {
    return {std::fabs(a.m)};
  }
  inline S min(S a, S b)
  {
    return a.m < b.m ? a : b;
  }    // as minpd, inline (no libm call)
  inline S mask_of(bool yes)
  {
    const uint64_t bits = yes ? ~uint64_t(0) : 0;
    double d;
    memcpy(&d, &bits, sizeof d);
    return {d};
  }
  inline bool is_set(S mask)
  {
    uint64_t bits;
    memcpy(&bits, &mask.m, sizeof bits);
    return bits != 0;
  }
  inline S less(S a, S b)
  {
    return mask_of(a.m < b.m);
  }
  inline S less_eq(S a, S b)
  {
    return mask_of(a.m <= b.m);
  }
  inline S operator&(S mask, S a)
  {
    return is_set(mask) ? a : S{0.0};
  }
  inline S operator|(S a, S b)
  {
    return mask_of(is_set(a) || is_set(b));
  }
  inline S select(S mask, S a, S b)
  {
    return is_set(mask) ? a : b;
  }
  inline bool any(S mask)
  {
    return is_set(mask);
  }

#if GRANCOH_PACKED
  struct P2 {
    __m128d m;
    static constexpr int LANES = 2;
    P2() = default;
    explicit P2(__m128d a) : m(a) {}
    static P2 all(double a) { return P2(_mm_set1_pd(a)); }
    static P2 zero() { return P2(_mm_setzero_pd()); }
    static P2 load(const double *p) { return P2(_mm_load_pd(p)); }
    // component c of a[idx[l]] in lane l; coefficient c of *p[l] in lane l
    static P2 gather(const Vec3 *a, const int *idx, double Vec3::*c)
    {
      return P2(_mm_set_pd(a[idx[1]].*c, a[idx[0]].*c));
    }
    static P2 gather(const Param *const *p, double Param::*c)
    {
      return P2(_mm_set_pd(p[1]->*c, p[0]->*c));
    }
  };
  inline void store(double *p, P2 a)
  {
    _mm_store_pd(p, a.m);
  }
  inline P2 operator+(P2 a, P2 b)
  {
    return P2(_mm_add_pd(a.m, b.m));
  }
  inline P2 operator-(P2 a, P2 b)
  {
    return P2(_mm_sub_pd(a.m, b.m));
  }
  inline P2 operator*(P2 a, P2 b)
  {
    return P2(_mm_mul_pd(a.m, b.m));
  }
  inline P2 operator/(P2 a, P2 b)
  {
    return P2(_mm_div_pd(a.m, b.m));
  }
  inline P2 operator-(P2 a)
  {
    return P2(_mm_xor_pd(a.m, _mm_set1_pd(-0.0)));
  }
  inline P2 operator&(P2 a, P2 b)
  {
    return P2(_mm_and_pd(a.m, b.m));
  }
  inline P2 operator|(P2 a, P2 b)
  {
    return P2(_mm_or_pd(a.m, b.m));
  }
  inline P2 sqrt(P2 a)
  {
    return P2(_mm_sqrt_pd(a.m));
  }
  inline P2 fabs(P2 a)
  {
    return P2(_mm_andnot_pd(_mm_set1_pd(-0.0), a.m));
  }
  inline P2 min(P2 a, P2 b)
  {
    return P2(_mm_min_pd(a.m, b.m));
  }    // a < b ? a : b
  inline P2 less(P2 a, P2 b)
  {
    return P2(_mm_cmplt_pd(a.m, b.m));
  }
  inline P2 less_eq(P2 a, P2 b)
  {
    return P2(_mm_cmple_pd(a.m, b.m));
  }
  inline P2 select(P2 mask, P2 a, P2 b)
  {
    return P2(_mm_or_pd(_mm_and_pd(mask.m, a.m), _mm_andnot_pd(mask.m, b.m)));
  }
  inline bool any(P2 mask)
  {
    return _mm_movemask_pd(mask.m) != 0;
  }

  struct P4 {
    __m256d m;
    static constexpr int LANES = 4;
    P4() = default;
    GRANCOH_AVX explicit P4(__m256d a) : m(a) {}
    GRANCOH_AVX static P4 all(double a) { return P4(_mm256_set1_pd(a)); }
    GRANCOH_AVX static P4 zero() { return P4(_mm256_setzero_pd()); }
    GRANCOH_AVX static P4 load(const double *p) { return P4(_mm256_load_pd(p)); }
    GRANCOH_AVX static P4 gather(const Vec3 *a, const int *idx, double Vec3::*c)
    {
      return P4(_mm256_set_pd(a[idx[3]].*c, a[idx[2]].*c, a[idx[1]].*c, a[idx[0]].*c));
    }
    GRANCOH_AVX static P4 gather(const Param *const *p, double Param::*c)
    {
      return P4(_mm256_set_pd(p[3]->*c, p[2]->*c, p[1]->*c, p[0]->*c));
    }
  };
  GRANCOH_AVX inline void store(double *p, P4 a)
  {
    _mm256_store_pd(p, a.m);
  }
  GRANCOH_AVX inline P4 operator+(P4 a, P4 b)
  {
    return P4(_mm256_add_pd(a.m, b.m));
  }
  GRANCOH_AVX inline P4 operator-(P4 a, P4 b)
  {
    return P4(_mm256_sub_pd(a.m, b.m));
  }
  GRANCOH_AVX inline P4 operator*(P4 a, P4 b)
  {
    return P4(_mm256_mul_pd(a.m, b.m));
  }
  GRANCOH_AVX inline P4 operator/(P4 a, P4 b)
  {
    return P4(_mm256_div_pd(a.m, b.m));
  }
  GRANCOH_AVX inline P4 operator-(P4 a)
  {
    return P4(_mm256_xor_pd(a.m, _mm256_set1_pd(-0.0)));
  }
  GRANCOH_AVX inline P4 operator&(P4 a, P4 b)
  {
    return P4(_mm256_and_pd(a.m, b.m));
  }
  GRANCOH_AVX inline P4 operator|(P4 a, P4 b)
  {
    return P4(_mm256_or_pd(a.m, b.m));
  }
  GRANCOH_AVX inline P4 sqrt(P4 a)
  {
    return P4(_mm256_sqrt_pd(a.m));
  }
  GRANCOH_AVX inline P4 fabs(P4 a)
  {
    return P4(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.m));
  }
  GRANCOH_AVX inline P4 min(P4 a, P4 b)
  {
    return P4(_mm256_min_pd(a.m, b.m));
  }
  GRANCOH_AVX inline P4 less(P4 a, P4 b)
  {
    return P4(_mm256_cmp_pd(a.m, b.m, _CMP_LT_OQ));
  }
  GRANCOH_AVX inline P4 less_eq(P4 a, P4 b)
  {
    return P4(_mm256_cmp_pd(a.m, b.m, _CMP_LE_OQ));
  }
  GRANCOH_AVX inline P4 select(P4 mask, P4 a, P4 b)
  {
    return P4(_mm256_blendv_pd(b.m, a.m, mask.m));
  }
  GRANCOH_AVX inline bool any(P4 mask)
  {
    return _mm256_movemask_pd(mask.m) != 0;
  }

  // the CPU runs AVX instructions; GRANCOH_NO_AVX=1 in the environment keeps SSE2 (to test it)
  inline bool have_avx()
  {
    static const bool yes = __builtin_cpu_supports("avx") && !getenv("GRANCOH_NO_AVX");
    return yes;
  }
#endif

}    // namespace GranCohesive
}    // namespace LAMMPS_NS

#endif
