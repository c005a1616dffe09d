/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix enforce2d/omp, LAMMPS's
   fix enforce2d with OpenMP threads (LAMMPS has no threaded version), each
   on the atoms whose forces fix omp summed on its core.  -sf omp picks it
   for fix enforce2d.

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_ENFORCE2D_OMP_H
#define LMP_FIX_ENFORCE2D_OMP_H

#include "fix_enforce2d.h"

namespace LAMMPS_NS {

class FixEnforce2DOMP : public FixEnforce2D {
 public:
  FixEnforce2DOMP(class LAMMPS *, int, char **);

  void post_force(int) override;
};

}    // namespace LAMMPS_NS

#endif
