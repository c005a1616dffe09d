/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix nve/disc/omp, fix nve/disc
   with OpenMP threads, each on the atoms whose forces fix omp summed on
   its core (GranCohesive::AtomRange).

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_NVE_DISC_OMP_H
#define LMP_FIX_NVE_DISC_OMP_H

#include "fix_nve_disc.h"

namespace LAMMPS_NS {

class FixNVEDiscOMP : public FixNVEDisc {
 public:
  FixNVEDiscOMP(class LAMMPS *, int, char **);

  void initial_integrate(int) override;
  void final_integrate() override;

 private:
  template <bool MOVE> void integrate();
};

}    // namespace LAMMPS_NS

#endif
