/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive: the packed (SIMD) force kernel, several pairs per
   instruction.  Internal to pair_gran_hooke_cohesive.cpp, which includes it.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_PACKED_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_PACKED_H

#include "pair_gran_hooke_cohesive.h"

#include <cstdint>
#include <cstdlib>
#include <vector>

namespace LAMMPS_NS {
namespace GranCohesive {
struct Vec3 {
  double x, y, z;
};
}    // namespace GranCohesive
}    // namespace LAMMPS_NS

/* ----------------------------------------------------------------------
   the packed kernel: the active pairs of many atoms i are collected first,
   then their contact forces are computed several at a time, one pair per
   lane (SSE2: 2 lanes; AVX, where the CPU has it: 4), each lane doing exactly
   the operations of Contact in the same order, so the result is bit for bit
   the scalar one; then the sums are done row by row in list order
------------------------------------------------------------------------- */

#if defined(__SSE2__) && defined(__GNUC__)
#include <immintrin.h>
#define GRANCOH_PACKED 1
#define GRANCOH_AVX __attribute__((target("avx")))
#else
#define GRANCOH_PACKED 0
#endif

/* the active pairs of many rows i (structure of arrays, padded to a multiple of the lanes):
   collected across rows so that every packed lane is used; rowend[] marks where
   the pairs of each atom i end, so the sums can be done row by row in list order */
namespace LAMMPS_NS {
struct PairGranHookeCohesive::PairBatch {
  static constexpr int SIZE = 256;    // pairs per batch: its arrays about fill L1
  int cap = 0;
  std::vector<double> store;
  std::vector<int> istore, jstore, rowstore;
  std::vector<const Param *> pstore;
  double *delx, *dely, *delz, *rsq, *radi, *radj, *delta;    // inputs, and the gap
  double *fx, *fy, *fz, *tix, *tiy, *tiz, *tjx, *tjy, *tjz;    // outputs
  int *i, *j, *rowend;
  const Param **p;
  static constexpr int NARRAYS = 16;
  static constexpr int LANES = 4;    // the widest packed kernel

  // room for n pairs (and the spare lane); drops what the batch held
  void reserve(int n)
  {
    if (n <= cap) return;
    cap = n + LANES + 16;
    cap = (cap + 3) & ~3;
    store.assign((size_t) NARRAYS * cap + 4, 0.0);
    istore.assign(cap, 0);
    jstore.assign(cap, 0);
    rowstore.assign(cap, 0);
    pstore.assign(cap, nullptr);
    double *base = store.data();
    while (reinterpret_cast<uintptr_t>(base) & 31) base++;    // 32-byte aligned arrays
    double **const arrays[NARRAYS] = {&delx, &dely, &delz, &rsq, &radi, &radj, &delta, &fx,
                                      &fy, &fz, &tix, &tiy, &tiz, &tjx, &tjy, &tjz};
    for (int k = 0; k < NARRAYS; k++) *arrays[k] = base + (size_t) k * cap;
    i = istore.data();
    j = jstore.data();
    rowend = rowstore.data();
    p = pstore.data();
  }

  // the spare lanes up to a multiple of lanes repeat the last pair; returns the padded count
  int pad(int n, int lanes)
  {
    const int padded = (n + lanes - 1) / lanes * lanes;
    double *const in[] = {delx, dely, delz, rsq, radi, radj};
    for (int k = n; k < padded; k++) {
      for (double *a : in) a[k] = a[n - 1];
      i[k] = i[n - 1];
      j[k] = j[n - 1];
      p[k] = p[n - 1];
    }
    return padded;
  }
};

namespace GranCohesive {
#if GRANCOH_PACKED
using Param = PairGranHookeCohesive::Param;

// one double per lane: SSE2 (2 lanes) and AVX (4 lanes, only called where the CPU has it)
struct P2 {
  __m128d m;
  static constexpr int LANES = 2;
  explicit P2(__m128d a) : m(a) {}
  static P2 all(double a) { return P2(_mm_set1_pd(a)); }
  static P2 zero() { return P2(_mm_setzero_pd()); }
  static P2 load(const double *p) { return P2(_mm_load_pd(p)); }
  // component c of a[idx[l]] in lane l; coefficient c of *p[l] in lane l
  static P2 gather(const Vec3 *a, const int *idx, double Vec3::*c)
  {
    return P2(_mm_set_pd(a[idx[1]].*c, a[idx[0]].*c));
  }
  static P2 gather(const Param *const *p, double Param::*c) { return P2(_mm_set_pd(p[1]->*c, p[0]->*c)); }
};
inline void store(double *p, P2 a) { _mm_store_pd(p, a.m); }
inline P2 operator+(P2 a, P2 b) { return P2(_mm_add_pd(a.m, b.m)); }
inline P2 operator-(P2 a, P2 b) { return P2(_mm_sub_pd(a.m, b.m)); }
inline P2 operator*(P2 a, P2 b) { return P2(_mm_mul_pd(a.m, b.m)); }
inline P2 operator/(P2 a, P2 b) { return P2(_mm_div_pd(a.m, b.m)); }
inline P2 operator-(P2 a) { return P2(_mm_xor_pd(a.m, _mm_set1_pd(-0.0))); }
inline P2 operator&(P2 a, P2 b) { return P2(_mm_and_pd(a.m, b.m)); }
inline P2 operator|(P2 a, P2 b) { return P2(_mm_or_pd(a.m, b.m)); }
inline P2 sqrt(P2 a) { return P2(_mm_sqrt_pd(a.m)); }
inline P2 fabs(P2 a) { return P2(_mm_andnot_pd(_mm_set1_pd(-0.0), a.m)); }
inline P2 min(P2 a, P2 b) { return P2(_mm_min_pd(a.m, b.m)); }    // a < b ? a : b, as minpd
inline P2 less(P2 a, P2 b) { return P2(_mm_cmplt_pd(a.m, b.m)); }    // masks: all bits or none
inline P2 less_eq(P2 a, P2 b) { return P2(_mm_cmple_pd(a.m, b.m)); }
inline P2 select(P2 mask, P2 a, P2 b) { return P2(_mm_or_pd(_mm_and_pd(mask.m, a.m), _mm_andnot_pd(mask.m, b.m))); }
inline bool any(P2 mask) { return _mm_movemask_pd(mask.m) != 0; }

struct P4 {
  __m256d m;
  static constexpr int LANES = 4;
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
GRANCOH_AVX inline void store(double *p, P4 a) { _mm256_store_pd(p, a.m); }
GRANCOH_AVX inline P4 operator+(P4 a, P4 b) { return P4(_mm256_add_pd(a.m, b.m)); }
GRANCOH_AVX inline P4 operator-(P4 a, P4 b) { return P4(_mm256_sub_pd(a.m, b.m)); }
GRANCOH_AVX inline P4 operator*(P4 a, P4 b) { return P4(_mm256_mul_pd(a.m, b.m)); }
GRANCOH_AVX inline P4 operator/(P4 a, P4 b) { return P4(_mm256_div_pd(a.m, b.m)); }
GRANCOH_AVX inline P4 operator-(P4 a) { return P4(_mm256_xor_pd(a.m, _mm256_set1_pd(-0.0))); }
GRANCOH_AVX inline P4 operator&(P4 a, P4 b) { return P4(_mm256_and_pd(a.m, b.m)); }
GRANCOH_AVX inline P4 operator|(P4 a, P4 b) { return P4(_mm256_or_pd(a.m, b.m)); }
GRANCOH_AVX inline P4 sqrt(P4 a) { return P4(_mm256_sqrt_pd(a.m)); }
GRANCOH_AVX inline P4 fabs(P4 a) { return P4(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.m)); }
GRANCOH_AVX inline P4 min(P4 a, P4 b) { return P4(_mm256_min_pd(a.m, b.m)); }
GRANCOH_AVX inline P4 less(P4 a, P4 b) { return P4(_mm256_cmp_pd(a.m, b.m, _CMP_LT_OQ)); }
GRANCOH_AVX inline P4 less_eq(P4 a, P4 b) { return P4(_mm256_cmp_pd(a.m, b.m, _CMP_LE_OQ)); }
GRANCOH_AVX inline P4 select(P4 mask, P4 a, P4 b) { return P4(_mm256_blendv_pd(b.m, a.m, mask.m)); }
GRANCOH_AVX inline bool any(P4 mask) { return _mm256_movemask_pd(mask.m) != 0; }

/* contact forces of the n pairs of a batch (n a multiple of the lanes of V); returns true if
   a pair needs the coincidence or overlap check; PLANAR as in Contact; UNIFORM: every pair has
   the coefficients *uni (b.p is not read).  Always inlined, so that it takes the instruction
   set of the function that calls it */
template <class V, int DASHPOT, int FRICTION, int PLANAR, int UNIFORM>
__attribute__((always_inline)) inline bool
packed_lanes(PairGranHookeCohesive::PairBatch &b, int n, const Param *uni, const Vec3 *v,
             const Vec3 *omega, double coincident2, double warn)
{
  constexpr int VEL = DASHPOT || FRICTION;
  const V zero = V::zero(), half = V::all(0.5), one = V::all(1.0), negwarn = V::all(-warn),
          cf2 = V::all(coincident2);
  V bad = zero;
  // local copies: the compiler then knows the stores below do not change them
  const double *_noalias const delx = b.delx, *_noalias const dely = b.dely,
                              *_noalias const delz = b.delz, *_noalias const rsqs = b.rsq,
                              *_noalias const radis = b.radi, *_noalias const radjs = b.radj;
  const int *_noalias const is = b.i, *_noalias const js = b.j;
  const Param *const *_noalias const ps = b.p;
  double *_noalias const fx = b.fx, *_noalias const fy = b.fy, *_noalias const fz = b.fz;
  double *_noalias const tix = b.tix, *_noalias const tiy = b.tiy, *_noalias const tiz = b.tiz;
  double *_noalias const tjx = b.tjx, *_noalias const tjy = b.tjy, *_noalias const tjz = b.tjz;
  double *_noalias const gap = b.delta;
  for (int k = 0; k < n; k += V::LANES) {
    const int *const ik = is + k, *const jk = js + k;
    const Param *const *const pk = ps + k;

    const V rsq = V::load(rsqs + k), ri = V::load(radis + k), radj = V::load(radjs + k);
    const V radsum = ri + radj;
    bad = bad | less_eq(rsq, cf2 * radsum * radsum);
    const V r = sqrt(rsq);
    const V rinv = one / r;
    const V n0 = V::load(delx + k) * rinv, n1 = V::load(dely + k) * rinv;
    const V n2 = PLANAR ? zero : V::load(delz + k) * rinv;
    const V delta = r - radsum;
    bad = bad | less(delta, negwarn * radsum);
    store(gap + k, delta);

    V fn = -(UNIFORM ? V::all(uni->kn) : V::gather(pk, &Param::kn)) * delta;
    V ft0 = zero, ft1 = zero, ft2 = zero;
    if (VEL) {
      const V dv0 = V::gather(v, ik, &Vec3::x) - V::gather(v, jk, &Vec3::x);
      const V dv1 = V::gather(v, ik, &Vec3::y) - V::gather(v, jk, &Vec3::y);
      const V dv2 = PLANAR ? zero : V::gather(v, ik, &Vec3::z) - V::gather(v, jk, &Vec3::z);
      const V vn = PLANAR ? dv0 * n0 + dv1 * n1 : dv0 * n0 + dv1 * n1 + dv2 * n2;
      if (DASHPOT) fn = fn - (UNIFORM ? V::all(uni->gamman) : V::gather(pk, &Param::gamman)) * vn;
      if (FRICTION) {
        const V w2 = ri * V::gather(omega, ik, &Vec3::z) + radj * V::gather(omega, jk, &Vec3::z);
        V vt0 = zero, vt1 = zero, vt2 = zero, vtsq = zero;
        if (PLANAR) {
          vt0 = dv0 - vn * n0 + w2 * n1;
          vt1 = dv1 - vn * n1 - w2 * n0;
          vtsq = vt0 * vt0 + vt1 * vt1;
        } else {
          const V w0 = ri * V::gather(omega, ik, &Vec3::x) + radj * V::gather(omega, jk, &Vec3::x);
          const V w1 = ri * V::gather(omega, ik, &Vec3::y) + radj * V::gather(omega, jk, &Vec3::y);
          vt0 = dv0 - vn * n0 - (w1 * n2 - w2 * n1);
          vt1 = dv1 - vn * n1 - (w2 * n0 - w0 * n2);
          vt2 = dv2 - vn * n2 - (w0 * n1 - w1 * n0);
          vtsq = vt0 * vt0 + vt1 * vt1 + vt2 * vt2;
        }
        const V slide = less(zero, vtsq);
        const V vt = sqrt(vtsq);
        const V fvisc = (UNIFORM ? V::all(uni->gammas) : V::gather(pk, &Param::gammas)) * vt;
        const V fcoul = (UNIFORM ? V::all(uni->mu) : V::gather(pk, &Param::mu)) * fabs(fn);
        const V fmag = min(fcoul, fvisc);
        // lanes that do not slide divide by 1 and are then zeroed, as Contact leaves them
        const V scale = -fmag / select(slide, vt, one);
        ft0 = slide & (scale * vt0);
        ft1 = slide & (scale * vt1);
        if (!PLANAR) ft2 = slide & (scale * vt2);
      }
    }
    store(fx + k, fn * n0 + ft0);
    store(fy + k, fn * n1 + ft1);
    if (!PLANAR) store(fz + k, fn * n2 + ft2);
    if (FRICTION) {
      const V cz = n0 * ft1 - n1 * ft0;
      const V li = ri + half * delta;
      const V lj = radj + half * delta;
      store(tiz + k, li * cz);
      store(tjz + k, lj * cz);
      if (!PLANAR) {
        const V cx = n1 * ft2 - n2 * ft1;
        const V cy = n2 * ft0 - n0 * ft2;
        store(tix + k, li * cx);
        store(tiy + k, li * cy);
        store(tjx + k, lj * cx);
        store(tjy + k, lj * cy);
      }
    }
  }
  return any(bad);
}

template <int DASHPOT, int FRICTION, int PLANAR, int UNIFORM>
bool packed_sse2(PairGranHookeCohesive::PairBatch &b, int n, const Param *uni, const Vec3 *v,
                 const Vec3 *omega, double coincident2, double warn)
{
  return packed_lanes<P2, DASHPOT, FRICTION, PLANAR, UNIFORM>(b, n, uni, v, omega, coincident2,
                                                              warn);
}

template <int DASHPOT, int FRICTION, int PLANAR, int UNIFORM>
GRANCOH_AVX bool packed_avx(PairGranHookeCohesive::PairBatch &b, int n, const Param *uni,
                            const Vec3 *v, const Vec3 *omega, double coincident2, double warn)
{
  return packed_lanes<P4, DASHPOT, FRICTION, PLANAR, UNIFORM>(b, n, uni, v, omega, coincident2,
                                                              warn);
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
