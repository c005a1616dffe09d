/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: the thread a piece of code runs
   on, and the local atoms a thread updates in this plugin's threaded fixes
   (fix nve/disc/omp, fix enforce2d/omp).

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#ifndef LMP_GRANCOH_OMP_ATOM_RANGE_H
#define LMP_GRANCOH_OMP_ATOM_RANGE_H

#include <algorithm>
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace LAMMPS_NS {
namespace GranCohesive {

  // the OpenMP thread number (0 without OpenMP)
  inline int thread_id()
  {
#if defined(_OPENMP)
    return omp_get_thread_num();
#else
    return 0;
#endif
  }

  // Thread tid of nthreads takes the atoms from .. to-1 of 0 .. nlocal-1: the atoms whose forces
  // and torques fix omp's reduction (data_reduce_thr, equal ranges of the nall owned and ghost
  // atoms) summed on the same thread, so that the force lines an integrator reads are still in
  // that core's cache, and the positions it writes are those the pair style's rows read there.
  struct AtomRange {
    int from, to;
    AtomRange(int nlocal, int nall, int nthreads, int tid)
    {
      const int delta = nall / nthreads + 1;
      from = std::min(nlocal, tid * delta);
      to = tid == nthreads - 1 ? nlocal : std::min(nlocal, from + delta);
    }
  };

}    // namespace GranCohesive
}    // namespace LAMMPS_NS

#endif
