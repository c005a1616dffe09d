/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: pair_style gran/hooke/cohesive/omp.
   Each thread runs the plain style's force loop on its share of the rows,
   with its own force and torque arrays, batch and sums of the global vector.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "pair_gran_hooke_cohesive_omp.h"
#include "pair_gran_hooke_cohesive_kernel.h"

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "suffix.h"
#include "timer.h"

#include "omp_compat.h"

#include <cstring>

using namespace LAMMPS_NS;

// the thread's tallies of energy and virial, reduced by fix omp
struct PairGranHookeCohesiveOMP::ThreadSink {
  PairGranHookeCohesiveOMP &pair;
  ThrData *thr;
  void tally(int i, int j, int nlocal, int newton, double evdwl, const double fij[3],
             const double del[3])
  {
    pair.ev_tally_xyz_thr(&pair, i, j, nlocal, newton, evdwl, 0.0, fij[0], fij[1], fij[2], del[0],
                          del[1], del[2], thr);
  }
};

/* ---------------------------------------------------------------------- */

PairGranHookeCohesiveOMP::PairGranHookeCohesiveOMP(LAMMPS *lmp) :
    PairGranHookeCohesive(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
  for (auto &k : thread_kernel) k = nullptr;
  nmax_thread_diss = 0;
  rows_split_at = -1;
}

PairGranHookeCohesiveOMP::~PairGranHookeCohesiveOMP()
{
  for (auto *b : thread_batch) delete b;
  for (auto &d : thread_diss) memory->destroy(d);
}

/* ---------------------------------------------------------------------- */

void PairGranHookeCohesiveOMP::bind_kernels()
{
  PairGranHookeCohesive::bind_kernels();
  kernel_table<ThreadSink>(thread_kernel);
}

/* ----------------------------------------------------------------------
   one contiguous block of rows per thread, of about equal numbers of
   neighbours (the cost of a row), redone at each neighbor list build.
   Contiguous, so that a thread's rows are the atoms that fix omp's
   reduction and this plugin's threaded fixes (GranCohesive::AtomRange)
   give to the same core: the force and position lines stay in its cache.
   Balanced by neighbours, so that a system dense in one part (a pour, a
   compression front) leaves no thread idle.  The split depends on the list
   alone: a thread count gives the same sums run after run.
------------------------------------------------------------------------- */

void PairGranHookeCohesiveOMP::split_rows(int nthreads)
{
  const int inum = list->inum;
  if (rows_split_at == neighbor->lastcall && (int) row_start.size() == nthreads + 1 &&
      row_start[nthreads] == inum)
    return;
  rows_split_at = neighbor->lastcall;
  row_start.assign(nthreads + 1, inum);
  row_start[0] = 0;
  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  double total = 0.0;
  for (int ii = 0; ii < inum; ii++) total += numneigh[ilist[ii]] + ROW_COST;
  double sum = 0.0;
  int t = 1;
  for (int ii = 0; ii < inum && t < nthreads; ii++) {
    sum += numneigh[ilist[ii]] + ROW_COST;
    while (t < nthreads && sum >= total * t / nthreads) row_start[t++] = ii + 1;
  }
}

/* ---------------------------------------------------------------------- */

void PairGranHookeCohesiveOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (terms_stale) update_terms();

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int index = kernel_index();
  while ((int) thread_batch.size() < nthreads) thread_batch.push_back(new PairBatch);
  thread_stats.assign((size_t) nthreads * NSTATS, 0.0);
  split_rows(nthreads);

  // dissipation steps: thread 0 tallies into the style's array, the others into their own
  // (a pair's j may be in another thread's rows), added up after the loop
  const bool diss = dissipation_flag;
  if (diss) {
    dissipation_begin();
    if (atom->nmax > nmax_thread_diss) {
      for (auto &d : thread_diss) memory->destroy(d);
      thread_diss.clear();
      nmax_thread_diss = atom->nmax;
    }
    while ((int) thread_diss.size() < nthreads - 1) {
      double **d = nullptr;
      memory->create(d, nmax_thread_diss, NDISS, "pair:thread_dissipation");
      thread_diss.push_back(d);
    }
  }

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag)
#endif
  {
#if defined(_OPENMP)
    const int tid = omp_get_thread_num();
#else
    const int tid = 0;
#endif
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    auto *f = (GranCohesive::Vec3 *) thr->get_f()[0];
    auto *torque = friction_on ? (GranCohesive::Vec3 *) thr->get_torque()[0] : nullptr;
    PairBatch *batch = thread_batch[tid];
    double *stats = &thread_stats[(size_t) tid * NSTATS];
    double **tdiss = nullptr;
    if (diss) {
      tdiss = tid ? thread_diss[tid - 1] : dissipation;
      if (tid && nall) memset(&tdiss[0][0], 0, sizeof(double) * nall * NDISS);
    }
    ThreadSink sink{*this, thr};
    const Rows rows{row_start[tid], row_start[tid + 1], f, torque, batch, stats, tdiss};
    (this->*thread_kernel[index])(rows, sink);

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  if (diss) {
    for (int t = 1; t < nthreads; t++) {
      double **const d = thread_diss[t - 1];
      for (int i = 0; i < nall; i++) {
        dissipation[i][DDASHPOT] += d[i][DDASHPOT];
        dissipation[i][DFRICTION] += d[i][DFRICTION];
      }
    }
    dissipation_end();
  }

  // the global vector: the threads' sums, and the largest overlap of any
  for (int k = 0; k < NSTATS; k++) pvector[k] = 0.0;
  for (int t = 0; t < nthreads; t++) {
    const double *s = &thread_stats[(size_t) t * NSTATS];
    for (int k = 0; k < NSTATS; k++)
      pvector[k] = k == MAXOVERLAP ? MAX(pvector[k], s[k]) : pvector[k] + s[k];
  }
  check_point();
}

/* ---------------------------------------------------------------------- */

double PairGranHookeCohesiveOMP::memory_usage()
{
  double bytes = memory_usage_thr() + PairGranHookeCohesive::memory_usage();
  for (const auto *b : thread_batch) bytes += b->bytes();
  bytes += (double) thread_diss.size() * nmax_thread_diss * NDISS * sizeof(double);
  return bytes;
}
