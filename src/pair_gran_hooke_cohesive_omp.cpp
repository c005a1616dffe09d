/* ----------------------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: pair_style gran/hooke/cohesive/omp.
   Each thread runs the plain style's force loop on its share of the rows,
   with its own force and torque arrays, batch and sums of the global vector.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "pair_gran_hooke_cohesive_omp.h"
#include "omp_atom_range.h"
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

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
// fix omp keeps the style that sums the threads' forces in protected members (its friend is
// ThrOMP, not the styles derived from it)
struct FixOMPReduction : public FixOMP {
  static void *&last_style(FixOMP *fix) { return fix->*(&FixOMPReduction::last_omp_style); }
  static void *last_hybrid(FixOMP *fix) { return fix->*(&FixOMPReduction::last_pair_hybrid); }
  static void mark_reduced(FixOMP *fix) { (fix->*(&FixOMPReduction::did_reduce))(); }
};
}    // namespace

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
  phased = 0;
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
   the rows in 2 nthreads contiguous blocks of about equal numbers of
   neighbours (the cost of a row), redone at each neighbor list build;
   thread t takes blocks 2t and 2t+1, so its rows are one contiguous range:
   the atoms that fix omp's reduction and this plugin's threaded fixes
   (GranCohesive::AtomRange) give to the same core, so that the force and
   position lines stay in its cache.  Balanced by neighbours, so that a
   system dense in one part (a pour, a compression front) leaves no thread
   idle.  The list is in spatial order: where no atom is touched by the
   rows of two even blocks, nor of two odd ones (blocks_apart), the threads
   run the even blocks, then the odd ones, all adding into atom->f and
   atom->torque directly (phased).  The split depends on the list alone: a
   thread count gives the same sums run after run.
------------------------------------------------------------------------- */

void PairGranHookeCohesiveOMP::split_rows(int nthreads)
{
  const int inum = list->inum;
  const int nblocks = 2 * nthreads;
  if (rows_split_at == neighbor->lastcall && (int) block_start.size() == nblocks + 1 &&
      block_start[nblocks] == inum)
    return;
  rows_split_at = neighbor->lastcall;
  block_start.assign(nblocks + 1, inum);
  block_start[0] = 0;
  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  double total = 0.0;
  for (int ii = 0; ii < inum; ii++) total += numneigh[ilist[ii]] + ROW_COST;
  double sum = 0.0;
  int b = 1;
  for (int ii = 0; ii < inum && b < nblocks; ii++) {
    sum += numneigh[ilist[ii]] + ROW_COST;
    while (b < nblocks && sum >= total * b / nblocks) block_start[b++] = ii + 1;
  }
  phased = nthreads > 1 && blocks_apart(nblocks) ? 1 : 0;
}

// whether no atom is touched by the rows of two even blocks, or of two odd ones
bool PairGranHookeCohesiveOMP::blocks_apart(int nblocks)
{
  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;
  touched_by.resize(atom->nlocal + atom->nghost);
  for (int parity = 0; parity < 2; parity++) {
    std::fill(touched_by.begin(), touched_by.end(), -1);
    for (int b = parity; b < nblocks; b += 2)
      for (int ii = block_start[b]; ii < block_start[b + 1]; ii++) {
        const int i = ilist[ii];
        if (touched_by[i] >= 0 && touched_by[i] != b) return false;
        touched_by[i] = b;
        for (int jj = 0; jj < numneigh[i]; jj++) {
          const int j = firstneigh[i][jj] & NEIGHMASK;
          if (touched_by[j] >= 0 && touched_by[j] != b) return false;
          touched_by[j] = b;
        }
      }
  }
  return true;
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

  // phased, and the last /omp style: the other threads' force and torque arrays hold fix omp's
  // zeros, and their sum into atom->f is left out
  void *const self = static_cast<Pair *>(this);
  const bool sum_left_out = phased && FixOMPReduction::last_style(fix) == self &&
      FixOMPReduction::last_hybrid(fix) == nullptr;
  if (sum_left_out) FixOMPReduction::last_style(fix) = nullptr;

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
    const int tid = GranCohesive::thread_id();
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    // phased: every thread adds into atom->f and atom->torque (fix omp's arrays of thread 0)
    auto *f = (GranCohesive::Vec3 *) (phased ? atom->f : thr->get_f())[0];
    auto *torque = friction_on
        ? (GranCohesive::Vec3 *) (phased ? atom->torque : thr->get_torque())[0]
        : nullptr;
    PairBatch *batch = thread_batch[tid];
    double *stats = &thread_stats[(size_t) tid * NSTATS];
    double **tdiss = nullptr;
    if (diss) {
      tdiss = tid ? thread_diss[tid - 1] : dissipation;
      if (tid && nall) memset(&tdiss[0][0], 0, sizeof(double) * nall * NDISS);
    }
    ThreadSink sink{*this, thr};
    for (int parity = 0; parity < 2; parity++) {
      const int b = 2 * tid + parity;
      const Rows rows{block_start[b], block_start[b + 1], f, torque, batch, stats, tdiss};
      (this->*thread_kernel[index])(rows, sink);
#if defined(_OPENMP)
      if (phased && parity == 0) {
#pragma omp barrier
      }
#endif
    }

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
  if (sum_left_out) {
    FixOMPReduction::last_style(fix) = self;
    FixOMPReduction::mark_reduced(fix);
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

/* ----------------------------------------------------------------------
   "omp_phased": whether the last compute ran its blocks in two phases into
   atom->f (1) or into the threads' own arrays (0)
------------------------------------------------------------------------- */

void *PairGranHookeCohesiveOMP::extract(const char *str, int &dim)
{
  if (strcmp(str, "omp_phased") == 0) {
    dim = 0;
    return (void *) &phased;
  }
  return PairGranHookeCohesive::extract(str, dim);
}

/* ---------------------------------------------------------------------- */

double PairGranHookeCohesiveOMP::memory_usage()
{
  double bytes = memory_usage_thr() + PairGranHookeCohesive::memory_usage();
  for (const auto *b : thread_batch) bytes += b->bytes();
  bytes += (double) thread_diss.size() * nmax_thread_diss * NDISS * sizeof(double);
  bytes += (double) (block_start.capacity() + touched_by.capacity()) * sizeof(int);
  return bytes;
}
