/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: pair_style gran/hooke/cohesive/omp,
   the same force loop run by OpenMP threads (LAMMPS's OPENMP package
   conventions: package omp, -sf omp, per-thread force and torque arrays
   reduced by fix omp).

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_OMP_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_OMP_H

#include "pair_gran_hooke_cohesive.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

class PairGranHookeCohesiveOMP : public PairGranHookeCohesive, public ThrOMP {
 public:
  PairGranHookeCohesiveOMP(class LAMMPS *);
  ~PairGranHookeCohesiveOMP() override;

  void compute(int, int) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

 protected:
  struct ThreadSink;    // tallies energy and virial into the thread's share
  Kernel<ThreadSink> thread_kernel[NKERNELS];
  std::vector<PairBatch *> thread_batch;    // one per thread, reused from step to step
  std::vector<double> thread_stats;         // NSTATS sums per thread
  std::vector<double **> thread_diss;       // per-atom dissipation of threads 1, 2, ...
  int nmax_thread_diss;
  std::vector<int> block_start;    // block b: rows block_start[b] .. block_start[b+1]-1
  int phased;                      // even blocks, then odd ones, into atom->f (split_rows)
  std::vector<int> touched_by;     // blocks_apart(): the block that touched an atom
  bigint rows_split_at;            // the neighbor list build they were split for
  static constexpr double ROW_COST = 2.0;    // a row's own cost, in neighbours

  void bind_kernels() override;
  void split_rows(int nthreads);
  bool blocks_apart(int nblocks);
};

}    // namespace LAMMPS_NS

#endif
