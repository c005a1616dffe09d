/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: what the force loops of the model
   find (an overlap beyond the warning bound, a contact without a normal, an
   atom grown out of its cutoff) and how it is reported, for every style that
   uses the model (the pair style, the walls).

   A force loop only records the first finding of each kind on its rank: no
   message and no collective inside the loop.  At a check point, a step every
   rank agrees on, report() makes one collective: rank 0 writes the first
   warning any rank found, and the first error stops every rank with
   error->all().  Nothing here depends on a style's class.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_GRAN_HOOKE_COHESIVE_FINDINGS_H
#define LMP_PAIR_GRAN_HOOKE_COHESIVE_FINDINGS_H

#include "lmptype.h"
#include <mpi.h>

#include <string>

namespace LAMMPS_NS {
class Error;
class LAMMPS;

namespace GranCohesive {

  // the bound of the overlap warning when a style is not given one: a fraction of
  // R_i + R_j (of R_i for a wall)
  inline constexpr double OVERLAP_WARN = 0.25;

  class Findings {
   public:
    // a new run: the overlap warning may be written again, nothing is pending
    void reset()
    {
      warned = false;
      warning.clear();
      failure.clear();
    }

    // whether an overlap would still be reported: the warning is written once per run
    bool overlap_open() const { return !warned && warning.empty(); }
    bool has_error() const { return !failure.empty(); }

    // keep the first overlap and the first error of this rank; text() formats the message
    // only then.  Threads of an /omp style may find one at the same time: one at a time
    // here (rare, so a critical section costs nothing in the loop)
    template <class Text> void overlap(Text &&text)
    {
#if defined(_OPENMP)
#pragma omp critical(grancoh_findings)
#endif
      if (overlap_open()) warning = text();
    }
    template <class Text> void error(Text &&text)
    {
#if defined(_OPENMP)
#pragma omp critical(grancoh_findings)
#endif
      if (failure.empty()) failure = text();
    }

    // collective, at a check point: rank 0 writes the first warning of any rank, the first
    // error of any rank stops the run; with maxoverlap, each rank's value becomes the largest
    // of all ranks on rank 0 and 0 on the others (summed by compute pair, it is the largest)
    void report(MPI_Comm world, Error *error, double *maxoverlap = nullptr);

   private:
    bool warned = false;
    std::string warning, failure;
  };

  // a step on which every rank checks: a new neighbor list, an energy step, the last
  // step of the run
  bool is_check_point(LAMMPS *lmp, bool energy_step);

}    // namespace GranCohesive
}    // namespace LAMMPS_NS

#endif
