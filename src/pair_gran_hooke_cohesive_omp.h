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

 protected:
  struct ThreadSink;                   // tallies energy and virial into the thread's share
  static constexpr int CHUNK = 128;    // rows a thread takes at a time
  Kernel<ThreadSink> thread_kernel[NKERNELS];
  std::vector<PairBatch *> thread_batch;    // one per thread, reused from step to step
  std::vector<double> thread_stats;         // NSTATS sums per thread
  std::vector<double **> thread_diss;       // per-atom dissipation of threads 1, 2, ...
  int nmax_thread_diss;

  void bind_kernels() override;
};

}    // namespace LAMMPS_NS

#endif
