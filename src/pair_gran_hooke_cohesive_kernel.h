/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: the force loop, shared by the
   plain style and its /omp variant.  Internal to their .cpp files.

   A driver hands eval() a share of the neighbor list (Rows: all of it, or
   one thread's) and a Sink that tallies energy and virial.  eval() scans
   each row for the pairs within reach, computes their contacts with the one
   force law (pair_gran_hooke_cohesive_law.h) one pair at a time (S) or
   several per instruction (P2, P4), and scatters forces and torques.  Rows
   are summed in list order whichever the lane type, so packed and scalar
   results are the same bit for bit.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_KERNEL_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_KERNEL_H

#include "pair_gran_hooke_cohesive.h"
#include "pair_gran_hooke_cohesive_law.h"

#include "atom.h"
#include "domain.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <utility>
#include <vector>

namespace LAMMPS_NS {

namespace GranCohesive {
  // pairs closer than this fraction of R_i + R_j have no defined normal
  constexpr double COINCIDENT = 1.0e-10;

  // the separation of atom i (at xi) from atom j and whether j is closer than reach (2D: no z)
  template <int PLANAR>
  inline bool within(const double xi[3], const Vec3 &xj, double reach, double del[3], double &rsq)
  {
    del[0] = xi[0] - xj.x;
    del[1] = xi[1] - xj.y;
    del[2] = PLANAR ? 0.0 : xi[2] - xj.z;
    rsq = del[0] * del[0] + del[1] * del[1];
    if (!PLANAR) rsq += del[2] * del[2];
    return rsq < reach * reach;
  }

  // what the pairs of atom i's row add up to, given to atom i once the row is done
  template <int FRICTION, int PLANAR> struct RowSums {
    double f[3] = {0.0, 0.0, 0.0}, t[3] = {0.0, 0.0, 0.0};
    void add(const double fij[3], const double ti[3])
    {
      f[0] += fij[0];
      f[1] += fij[1];
      if (!PLANAR) f[2] += fij[2];
      if (FRICTION) {
        if (!PLANAR) {
          t[0] -= ti[0];
          t[1] -= ti[1];
        }
        t[2] -= ti[2];
      }
    }
    void give(Vec3 &fi, Vec3 *ti) const
    {
      fi.x += f[0];
      fi.y += f[1];
      if (!PLANAR) fi.z += f[2];
      if (FRICTION) {
        if (!PLANAR) {
          ti->x += t[0];
          ti->y += t[1];
        }
        ti->z += t[2];
      }
    }
  };

  // what a pair does to atom j: the opposite force and its own torque
  template <int FRICTION, int PLANAR>
  inline void push_j(Vec3 &fj, Vec3 *tj, const double fij[3], const double tji[3])
  {
    fj.x -= fij[0];
    fj.y -= fij[1];
    if (!PLANAR) fj.z -= fij[2];
    if (FRICTION) {
      if (!PLANAR) {
        tj->x -= tji[0];
        tj->y -= tji[1];
      }
      tj->z -= tji[2];
    }
  }
}    // namespace GranCohesive

/* the active pairs of many rows i (structure of arrays, padded to a multiple of the lanes):
   collected across rows so that every packed lane is used; rowend[] marks where
   the pairs of each atom i end, so the sums can be done row by row in list order */
struct PairGranHookeCohesive::PairBatch {
  static constexpr int SIZE = 256;    // pairs per batch: its arrays about fill L1
  static constexpr int NARRAYS = 16;
  static constexpr int LANES = 4;    // the widest packed kernel
  int cap = 0;
  std::vector<double> store;
  std::vector<int> istore, jstore, rowstore;
  std::vector<const Param *> pstore;
  double *delx, *dely, *delz, *rsq, *radi, *radj, *gap;        // inputs, and the gap
  double *fx, *fy, *fz, *tix, *tiy, *tiz, *tjx, *tjy, *tjz;    // outputs
  int *i, *j, *rowend;
  const Param **p;

  double bytes() const
  {
    return (double) store.size() * sizeof(double) +
        (double) (istore.size() + jstore.size() + rowstore.size()) * sizeof(int) +
        (double) pstore.size() * sizeof(const Param *);
  }

  // room for n pairs (and the spare lanes); drops what the batch held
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
    double **const arrays[NARRAYS] = {&delx, &dely, &delz, &rsq, &radi, &radj, &gap, &fx,
                                      &fy,   &fz,   &tix,  &tiy, &tiz,  &tjx,  &tjy, &tjz};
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

// one driver's share of the force loop: rows [from, to) of the neighbor list, forces and
// torques into f and torque, the global vector's sums (energy steps) into stats, the per-atom
// dissipated power (dissipation steps) into diss
struct PairGranHookeCohesive::Rows {
  int from, to;
  GranCohesive::Vec3 *f, *torque;
  PairBatch *batch;
  double *stats;
  double **diss;
};

// the plain style: energy and virial through Pair's tallies
struct PairGranHookeCohesive::PlainSink {
  PairGranHookeCohesive &pair;
  void tally(int i, int j, int nlocal, int newton, double evdwl, const double fij[3],
             const double del[3])
  {
    pair.ev_tally_xyz(i, j, nlocal, newton, evdwl, 0.0, fij[0], fij[1], fij[2], del[0], del[1],
                      del[2]);
  }
};

namespace GranCohesive {
#if GRANCOH_PACKED
  // coefficient c of the pairs in the lanes: *uni's broadcast (UNIFORM) or gathered per pair.
  // Always inlined (no lambda): a P4 passed to or from a function compiled without AVX breaks
  // the calling convention where the compiler does not inline it (a Debug build)
  template <class V, int UNIFORM>
  __attribute__((always_inline)) inline V lane_coeff(const Param *uni, const Param *const *pk,
                                                     double Param::*c)
  {
    return UNIFORM ? V::all(uni->*c) : V::gather(pk, c);
  }

  /* the contacts of the n pairs of a batch (n a multiple of the lanes of V), stored in its
   output arrays; returns true if a pair needs the coincidence or overlap check.  UNIFORM:
   every pair has the coefficients *uni (b.p is not read).  Always inlined, so that it takes
   the instruction set of the function that calls it */
  template <class V, int DASHPOT, int FRICTION, int PLANAR, int UNIFORM>
  __attribute__((always_inline)) inline bool
  packed_lanes(PairGranHookeCohesive::PairBatch &b, int n, const Param *uni, const Vec3 *v,
               const Vec3 *omega, double coincident2, double warn)
  {
    const V negwarn = V::all(-warn), cf2 = V::all(coincident2), zero = V::zero();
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
    double *_noalias const gap = b.gap;
    for (int k = 0; k < n; k += V::LANES) {
      const Param *const *const pk = ps + k;
      const LaneCoeffs<V> c{lane_coeff<V, UNIFORM>(uni, pk, &Param::kn),
                            lane_coeff<V, UNIFORM>(uni, pk, &Param::gamman),
                            lane_coeff<V, UNIFORM>(uni, pk, &Param::gammas),
                            lane_coeff<V, UNIFORM>(uni, pk, &Param::mu)};
      const V rsq = V::load(rsqs + k), ri = V::load(radis + k), rj = V::load(radjs + k);
      const V del[3] = {V::load(delx + k), V::load(dely + k), PLANAR ? zero : V::load(delz + k)};
      V dv[3], w[3];
      motion<V, DASHPOT, FRICTION, PLANAR>(v, omega, is + k, js + k, ri, rj, dv, w);
      const Contact<V, DASHPOT, FRICTION, PLANAR> ct(del, rsq, ri, rj, c, dv, w);

      const V radsum = ri + rj;
      bad = bad | less_eq(rsq, cf2 * radsum * radsum) | less(ct.gap, negwarn * radsum);
      store(gap + k, ct.gap);
      store(fx + k, ct.f[0]);
      store(fy + k, ct.f[1]);
      if (!PLANAR) store(fz + k, ct.f[2]);
      if (FRICTION) {
        store(tiz + k, ct.ti[2]);
        store(tjz + k, ct.tj[2]);
        if (!PLANAR) {
          store(tix + k, ct.ti[0]);
          store(tiy + k, ct.ti[1]);
          store(tjx + k, ct.tj[0]);
          store(tjy + k, ct.tj[1]);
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
#endif
}    // namespace GranCohesive

/* ----------------------------------------------------------------------
   the force loop; terms that are off compile away with their memory traffic.
   Steps without energy or virial, with friction and without special bonds
   take the packed lanes; the scalar loop does the rest.  Without friction
   (one sqrt and one division per pair) collecting the pairs costs more than
   the lanes save: 10 % more instructions in 2D and 3D, no faster in time.
   DISSIPATION (the steps fix pair reads the per-atom power) takes the scalar loop
------------------------------------------------------------------------- */

template <int DASHPOT, int ATTRACT, int FRICTION, int PLANAR, int EVFLAG, int NEWTON_PAIR,
          int SPECIAL, int DISSIPATION, class Sink>
void PairGranHookeCohesive::eval(const Rows &rows, Sink &sink)
{
#if GRANCOH_PACKED
  if (!EVFLAG && FRICTION && !SPECIAL && !DISSIPATION) {
    packed_rows<DASHPOT, ATTRACT, PLANAR, NEWTON_PAIR>(rows);
    return;
  }
#endif
  scalar_rows<DASHPOT, ATTRACT, FRICTION, PLANAR, EVFLAG, NEWTON_PAIR, SPECIAL, DISSIPATION>(rows,
                                                                                             sink);
}

/* the pairs of rows one at a time; SPECIAL: special bonds scale a pair by its special_lj;
   DISSIPATION: each pair gives half its dissipated power to each partner, a ghost's half
   to the ghost (newton on: reverse communicated) or none (newton off: the rank owning the
   ghost tallies it) */
template <int DASHPOT, int ATTRACT, int FRICTION, int PLANAR, int EVFLAG, int NEWTON_PAIR,
          int SPECIAL, int DISSIPATION, class Sink>
void PairGranHookeCohesive::scalar_rows(const Rows &rows, Sink &sink)
{
  using namespace GranCohesive;
  const auto *_noalias const x = (const Vec3 *) atom->x[0];
  const auto *_noalias const v = (DASHPOT || FRICTION) ? (const Vec3 *) atom->v[0] : nullptr;
  const auto *_noalias const omega = FRICTION ? (const Vec3 *) atom->omega[0] : nullptr;
  const double *_noalias const radius = atom->radius;
  const int *_noalias const type = atom->type;
  const double *const special_lj = force->special_lj;
  const int nlocal = atom->nlocal, np1 = atom->ntypes + 1;
  const double warn = overlap_warn;
  const bool stats = EVFLAG && eflag_global;
  double tally[NSTATS] = {0.0, 0.0, 0.0, 0.0, 0.0};

  // locals: the calls in the loop (record_*) could otherwise change them for the compiler
  const int *_noalias const ilist = list->ilist;
  const int *_noalias const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;
  auto *_noalias const f = rows.f;
  auto *_noalias const torque = rows.torque;
  for (int ii = rows.from; ii < rows.to; ii++) {
    const int i = ilist[ii];
    const double xi[3] = {x[i].x, x[i].y, PLANAR ? 0.0 : x[i].z};
    const double radi = radius[i];
    const Param *_noalias const prow = params + type[i] * np1;
    const int *_noalias const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    RowSums<FRICTION, PLANAR> sums;

    for (int jj = 0; jj < jnum; jj++) {
      double factor = 1.0;
      if (SPECIAL) {
        factor = special_lj[sbmask(jlist[jj])];
        if (factor == 0.0) continue;
      }
      const int j = jlist[jj] & NEIGHMASK;
      const Param &p = prow[type[j]];
      const double radj = radius[j], radsum = radi + radj;
      double del[3], rsq;
      if (!within<PLANAR>(xi, x[j], contact_reach<ATTRACT>(radsum, p.range), del, rsq)) continue;
      if (rsq <= COINCIDENT * COINCIDENT * radsum * radsum) {
        record_coincident(i, j);    // no normal: the pair is left out
        continue;
      }

      const S d[3] = {{del[0]}, {del[1]}, {del[2]}}, ri{radi}, rj{radj};
      S dv[3], w[3];
      motion<S, DASHPOT, FRICTION, PLANAR>(v, omega, &i, &j, ri, rj, dv, w);
      const Contact<S, DASHPOT, FRICTION, PLANAR> c(
          d, {rsq}, ri, rj, {{p.kn}, {p.gamman}, {p.gammas}, {p.mu}}, dv, w);
      const double gap = c.gap.m;
      if (gap < -warn * radsum) record_overlap(i, j, gap, radsum);
      double fij[3] = {c.f[0].m, c.f[1].m, c.f[2].m};
      double ti[3] = {0.0, 0.0, 0.0}, tj[3] = {0.0, 0.0, 0.0};
      if (FRICTION)
        for (int k = 0; k < 3; k++) {
          ti[k] = c.ti[k].m;
          tj[k] = c.tj[k].m;
        }
      if (SPECIAL)
        for (int k = 0; k < 3; k++) {
          fij[k] *= factor;
          ti[k] *= factor;
          tj[k] *= factor;
        }
      sums.add(fij, ti);
      const bool jown = NEWTON_PAIR || j < nlocal;
      if (jown) push_j<FRICTION, PLANAR>(f[j], FRICTION ? &torque[j] : nullptr, fij, tj);

      // if constexpr: without DISSIPATION the loop compiles to the code it had before
      if constexpr (DISSIPATION) {
        double **const diss = rows.diss;
        const double pd = DASHPOT ? 0.5 * factor * c.pdash.m : 0.0;
        const double pf = FRICTION ? 0.5 * factor * c.pfric.m : 0.0;
        diss[i][DDASHPOT] += pd;
        diss[i][DFRICTION] += pf;
        if (jown) {
          diss[j][DDASHPOT] += pd;
          diss[j][DFRICTION] += pf;
        }
      }

      if (EVFLAG) {
        const double evdwl = eflag_either ? factor * 0.5 * p.kn * (gap * gap - p.range * p.range)
                                          : 0.0;
        sink.tally(i, j, nlocal, NEWTON_PAIR, evdwl, fij, del);
        if (stats) {
          const double share =
              jown ? factor : 0.5 * factor;    // a pair shared with another rank counts half
          tally[NPAIRS] += jown ? 1.0 : 0.5;
          if (gap > 0.0) tally[NATTRACT] += jown ? 1.0 : 0.5;
          tally[MAXOVERLAP] = fmax(tally[MAXOVERLAP], -gap);
          tally[PDASHPOT] += share * c.pdash.m;
          tally[PFRICTION] += share * c.pfric.m;
        }
      }
    }
    sums.give(f[i], FRICTION ? &torque[i] : nullptr);
  }
  if (stats)
    for (int k = 0; k < NSTATS; k++)
      rows.stats[k] = k == MAXOVERLAP ? fmax(rows.stats[k], tally[k]) : rows.stats[k] + tally[k];
}

#if GRANCOH_PACKED
// the forces and torques of a computed batch given to atoms i and j, row by row in list order;
// check: some pair needs the coincidence or overlap check
template <int PLANAR, int NEWTON_PAIR>
void PairGranHookeCohesive::scatter_batch(const PairBatch &b, int nrows, bool check,
                                          GranCohesive::Vec3 *_noalias f,
                                          GranCohesive::Vec3 *_noalias torque)
{
  using namespace GranCohesive;
  const int nlocal = atom->nlocal;
  const double warn = overlap_warn, coincident2 = COINCIDENT * COINCIDENT;
  const int *_noalias const bi = b.i, *_noalias const bj = b.j, *_noalias const rowend = b.rowend;
  const double *_noalias const rsq = b.rsq, *_noalias const radi = b.radi,
                               *_noalias const radj = b.radj, *_noalias const gap = b.gap;
  const double *_noalias const fx = b.fx, *_noalias const fy = b.fy, *_noalias const fz = b.fz;
  const double *_noalias const tix = b.tix, *_noalias const tiy = b.tiy,
                               *_noalias const tiz = b.tiz;
  const double *_noalias const tjx = b.tjx, *_noalias const tjy = b.tjy,
                               *_noalias const tjz = b.tjz;
  int k = 0;
  for (int row = 0; row < nrows; row++) {
    const int i = bi[k];
    RowSums<1, PLANAR> sums;
    for (; k < rowend[row]; k++) {
      const int j = bj[k];
      if (check) {
        const double radsum = radi[k] + radj[k];
        if (rsq[k] <= coincident2 * radsum * radsum) {
          record_coincident(i, j);    // no normal: the pair is left out
          continue;
        }
        if (gap[k] < -warn * radsum) record_overlap(i, j, gap[k], radsum);
      }
      const double fij[3] = {fx[k], fy[k], PLANAR ? 0.0 : fz[k]};
      const double ti[3] = {PLANAR ? 0.0 : tix[k], PLANAR ? 0.0 : tiy[k], tiz[k]};
      const double tj[3] = {PLANAR ? 0.0 : tjx[k], PLANAR ? 0.0 : tjy[k], tjz[k]};
      sums.add(fij, ti);
      if (NEWTON_PAIR || j < nlocal) push_j<1, PLANAR>(f[j], &torque[j], fij, tj);
    }
    sums.give(f[i], &torque[i]);
  }
}

// the pairs of rows collected in batches and computed several per instruction (with friction)
template <int DASHPOT, int ATTRACT, int PLANAR, int NEWTON_PAIR>
void PairGranHookeCohesive::packed_rows(const Rows &rows)
{
  using namespace GranCohesive;
  const auto *_noalias const x = (const Vec3 *) atom->x[0];
  const auto *_noalias const v = (const Vec3 *) atom->v[0];
  const auto *_noalias const omega = (const Vec3 *) atom->omega[0];
  const double *_noalias const radius = atom->radius;
  const int *_noalias const type = atom->type;
  const int np1 = atom->ntypes + 1;
  const double warn = overlap_warn, coincident2 = COINCIDENT * COINCIDENT;
  const bool avx = have_avx();
  const Param *const uni = uniform >= 0 ? params + uniform : nullptr;    // see bind_kernels()

  // room for a full batch plus the longest possible row: the arrays stay put during the step
  // locals: the calls in the loop (record_*) could otherwise change them for the compiler
  const int *_noalias const ilist = list->ilist;
  const int *_noalias const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;
  auto *_noalias const f = rows.f;
  auto *_noalias const torque = rows.torque;
  PairBatch &b = *rows.batch;
  b.reserve(PairBatch::SIZE + neighbor->oneatom + 1);
  double *_noalias const bdelx = b.delx, *_noalias const bdely = b.dely,
                         *_noalias const bdelz = b.delz, *_noalias const brsq = b.rsq,
                         *_noalias const bradi = b.radi, *_noalias const bradj = b.radj;
  int *_noalias const bi = b.i, *_noalias const bj = b.j, *_noalias const browend = b.rowend;
  const Param **_noalias const bp = b.p;
  int n = 0, nrows = 0;

  // the forces of the pairs in the batch, a lane each, then their sums row by row
  auto flush = [&]() {
    bool check;
    if (avx)
      check = uni
          ? packed_avx<DASHPOT, 1, PLANAR, 1>(b, b.pad(n, 4), uni, v, omega, coincident2, warn)
          : packed_avx<DASHPOT, 1, PLANAR, 0>(b, b.pad(n, 4), uni, v, omega, coincident2, warn);
    else
      check = uni
          ? packed_sse2<DASHPOT, 1, PLANAR, 1>(b, b.pad(n, 2), uni, v, omega, coincident2, warn)
          : packed_sse2<DASHPOT, 1, PLANAR, 0>(b, b.pad(n, 2), uni, v, omega, coincident2, warn);
    scatter_batch<PLANAR, NEWTON_PAIR>(b, nrows, check, f, torque);
    n = nrows = 0;
  };

  for (int ii = rows.from; ii < rows.to; ii++) {
    const int i = ilist[ii];
    const double xi[3] = {x[i].x, x[i].y, PLANAR ? 0.0 : x[i].z};
    const double radi = radius[i];
    const Param *_noalias const prow = params + type[i] * np1;
    const int *_noalias const jlist = firstneigh[i];
    const int jnum = numneigh[i];

    // the pairs within reach, in list order
    const int first = n;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double radj = radius[j];
      const double reach = contact_reach<ATTRACT>(
          radi + radj, ATTRACT ? (uni ? uni->range : prow[type[j]].range) : 0.0);
      double del[3], rsq;
      if (!within<PLANAR>(xi, x[j], reach, del, rsq)) continue;
      if (!uni) bp[n] = prow + type[j];
      bdelx[n] = del[0];
      bdely[n] = del[1];
      if (!PLANAR) bdelz[n] = del[2];
      brsq[n] = rsq;
      bradi[n] = radi;
      bradj[n] = radj;
      bi[n] = i;
      bj[n] = j;
      n++;
    }
    if (n > first) browend[nrows++] = n;
    if (n >= PairBatch::SIZE) flush();
  }
  if (n) flush();
}
#endif

/* ---------------------------------------------------------------------- */

/* the kernel table: entry special*4 + evflag*2 + newton (kernel_index()) of the terms in
   use (dashpot*4 + attraction*2 + friction) and the dimension (2D: the planar kernels),
   every combination an instantiation of eval().  Entries 8 + special*2 + newton are for the
   steps that tally the per-atom dissipation: they share the scalar loop's tallies with energy
   and virial (EVFLAG; Pair's tallies do nothing on a step without either), so the tally
   costs 4 instantiations per row, not 8; terms without dashpot and friction dissipate
   nothing and take the plain energy entries */

namespace GranCohesive {
  // the entry of the kernel table for a step's flags (kernel_index()), and the flags of entry
  // k (kernel_row()): the one rule, checked below to map each way
  constexpr int kernel_entry(int special, int evflag, int newton, int dissipation)
  {
    return dissipation ? 8 + special * 2 + newton : special * 4 + evflag * 2 + newton;
  }
  constexpr int entry_evflag(int k)
  {
    return k >= 8 ? 1 : (k >> 1) & 1;
  }
  constexpr int entry_special(int k)
  {
    return k >= 8 ? (k >> 1) & 1 : (k >> 2) & 1;
  }
  constexpr int entry_dissipation(int k, int terms)
  {
    return k >= 8 && (terms & 5) ? 1 : 0;    // only the dashpot (4) and friction (1) dissipate
  }
  constexpr bool entries_round_trip(int nkernels)
  {
    for (int k = 0; k < nkernels; k++)
      if (kernel_entry(entry_special(k), entry_evflag(k), k & 1, k >= 8) != k) return false;
    return true;
  }
}    // namespace GranCohesive

template <int TERMS, int PLANAR, class Sink, int... K>
void PairGranHookeCohesive::kernel_row(Kernel<Sink> *table, std::integer_sequence<int, K...>)
{
  using namespace GranCohesive;
  ((table[K] = &PairGranHookeCohesive::eval<(TERMS >> 2) & 1, (TERMS >> 1) & 1, TERMS & 1, PLANAR,
                                            entry_evflag(K), K & 1, entry_special(K),
                                            entry_dissipation(K, TERMS), Sink>),
   ...);
}

template <int PLANAR, class Sink, int... TERMS>
void PairGranHookeCohesive::kernel_rows(Kernel<Sink> *table, int terms,
                                        std::integer_sequence<int, TERMS...>)
{
  ((terms == TERMS ? kernel_row<TERMS, PLANAR>(table, std::make_integer_sequence<int, NKERNELS>())
                   : void()),
   ...);
}

template <class Sink> void PairGranHookeCohesive::kernel_table(Kernel<Sink> *table)
{
  static_assert(GranCohesive::entries_round_trip(NKERNELS),
                "kernel_entry() and entry_*() give one table layout");
  const int terms = dashpot_on * 4 + attract_on * 2 + friction_on;
  if (domain->dimension == 2)
    kernel_rows<1>(table, terms, std::make_integer_sequence<int, 8>());
  else
    kernel_rows<0>(table, terms, std::make_integer_sequence<int, 8>());
}

}    // namespace LAMMPS_NS

#endif
