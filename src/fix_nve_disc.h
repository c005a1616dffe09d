/* -*- c++ -*- ----------------------------------------------------------
   gran/hooke/cohesive plugin for LAMMPS: fix nve/disc, LAMMPS's
   fix nve/sphere with the disc keyword, as a style of its own so that
   -sf omp finds its threaded version, fix nve/disc/omp (LAMMPS's
   fix nve/sphere/omp integrates discs with a sphere's inertia).

   This software is distributed under the GNU General Public License,
   version 2 (see LICENSE).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_NVE_DISC_H
#define LMP_FIX_NVE_DISC_H

#include "fix_nve_sphere.h"

namespace LAMMPS_NS {

class FixNVEDisc : public FixNVESphere {
 public:
  FixNVEDisc(class LAMMPS *, int, char **);

 protected:
  bool updates_dipole;    // the update keyword: the dipole is integrated as well
};

}    // namespace LAMMPS_NS

#endif
